// Introspection of a planned task: one node per stage, in the shape of the stage tree.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace graspsim::planner::task {

enum class StageKind {
  kGenerator,
  kPropagatingForward,
  kPropagatingBackward,
  kConnecting,
  kSerialContainer,
  kAlternatives,
  kFallbacks
};
const char* toString(StageKind kind);

struct StageReport {
  std::string name;
  StageKind kind = StageKind::kSerialContainer;
  std::string type;    // toString(kind): "Generator", "SerialContainer", ...
  std::string status;  // "not_run", "succeeded", "failed", "timed_out"
  std::size_t solutions = 0;
  std::size_t failures = 0;
  double time_ms = 0.0;  // compute time of the stage's own calls; containers: of their children
  std::optional<double> min_cost;  // over solutions; empty without solutions
  std::optional<double> max_cost;
  std::vector<std::string> comments;  // failure comments "Stage: reason", the first few kept
  std::vector<StageReport> children;

  // Indented text, one stage a line with its comments below it:
  //   pick (SerialContainer) succeeded: 2 solutions, 3 failures, 1.2 ms, cost 3..5
  //     grasp (Generator) succeeded: 5 solutions, 0 failures, 0.1 ms, cost 0..1
  std::string toText() const;
  nlohmann::json toJson() const;
};

}  // namespace graspsim::planner::task
