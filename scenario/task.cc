#include "scenario/task.h"

#include <string>
#include <variant>
#include <vector>

namespace graspsim::scenario {

const StageProperty* StageSpec::find(const std::string& key) const {
  const auto it = properties.find(key);
  return it == properties.end() ? nullptr : &it->second;
}

std::optional<double> StageSpec::number(const std::string& key) const {
  const StageProperty* p = find(key);
  if (!p || !std::holds_alternative<double>(p->value)) return std::nullopt;
  return std::get<double>(p->value);
}

double StageSpec::number(const std::string& key, double fallback) const {
  return number(key).value_or(fallback);
}

std::optional<std::string> StageSpec::text(const std::string& key) const {
  const StageProperty* p = find(key);
  if (!p || !std::holds_alternative<std::string>(p->value)) return std::nullopt;
  return std::get<std::string>(p->value);
}

std::string StageSpec::text(const std::string& key, const std::string& fallback) const {
  return text(key).value_or(fallback);
}

std::vector<double> StageSpec::vec(const std::string& key) const {
  const StageProperty* p = find(key);
  if (!p || !std::holds_alternative<std::vector<double>>(p->value)) return {};
  return std::get<std::vector<double>>(p->value);
}

std::vector<std::string> StageSpec::texts(const std::string& key) const {
  const StageProperty* p = find(key);
  if (!p || !std::holds_alternative<std::vector<std::string>>(p->value)) return {};
  return std::get<std::vector<std::string>>(p->value);
}

}  // namespace graspsim::scenario
