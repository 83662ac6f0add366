// graspsim plan: benchmark-style planning in a scenario's scene. N random collision-free
// start/goal queries, planned with OMPL over the MuJoCo collision checker, plus IK statistics
// on the goals' TCP poses. The scenario's objects enter the planning scene as known obstacles
// (as if perceived exactly), padded.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace graspsim::cli {

struct PlanArgs {
  std::string scenario;
  int queries = 50;
  std::optional<uint64_t> seed;  // default: the scenario's
  std::string planner = "RRTConnect";
  double time_budget_s = 2.0;
  std::string out = "out/plan";
};

// Prints a summary, writes DIR/plan.json; exit code 0 all solved, 1 some failed, 2 bad input.
CLI::App* addPlanCommand(CLI::App& app, PlanArgs& args);

int planCommand(const PlanArgs& args);

}  // namespace graspsim::cli
