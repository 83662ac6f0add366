#include "planner/task/report.h"

#include <cstdio>

namespace graspsim::planner::task {
namespace {

// Comments shown per stage in text; the JSON keeps all that were recorded.
constexpr std::size_t kTextComments = 5;

void appendText(const StageReport& r, int depth, std::string& text) {
  const std::string indent(2 * static_cast<std::size_t>(depth), ' ');
  char numbers[160];
  std::snprintf(numbers, sizeof numbers, ": %zu solutions, %zu failures, %.3f ms", r.solutions,
                r.failures, r.time_ms);
  text += indent;
  text += r.name;
  text += " (";
  text += r.type;
  text += ") ";
  text += r.status;
  text += numbers;
  if (r.min_cost && r.max_cost) {
    std::snprintf(numbers, sizeof numbers, ", cost %g..%g", *r.min_cost, *r.max_cost);
    text += numbers;
  }
  text += '\n';
  for (std::size_t i = 0; i < r.comments.size() && i < kTextComments; ++i) {
    text += indent;
    text += "  - ";
    text += r.comments[i];
    text += '\n';
  }
  if (r.failures > kTextComments) {
    std::snprintf(numbers, sizeof numbers, "  - ... %zu failures in all\n", r.failures);
    text += indent;
    text += numbers;
  }
  for (const StageReport& child : r.children) appendText(child, depth + 1, text);
}

}  // namespace

std::string StageReport::toText() const {
  std::string text;
  appendText(*this, 0, text);
  return text;
}

nlohmann::json StageReport::toJson() const {
  nlohmann::json j = {{"name", name},          {"type", type},
                      {"status", status},      {"solutions", solutions},
                      {"failures", failures},  {"time_ms", time_ms},
                      {"comments", comments},  {"children", nlohmann::json::array()}};
  j["min_cost"] = min_cost ? nlohmann::json(*min_cost) : nlohmann::json(nullptr);
  j["max_cost"] = max_cost ? nlohmann::json(*max_cost) : nlohmann::json(nullptr);
  for (const StageReport& child : children) j["children"].push_back(child.toJson());
  return j;
}

}  // namespace graspsim::planner::task
