// Small pieces shared by the graspsim subcommands.
#pragma once

#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "scenario/perception_checks.h"
#include "scenario/scenario.h"

namespace graspsim::runner {

// Loads a scenario; on validation errors prints every one of them to stderr and returns nullopt
// (the caller exits with 2). Its warnings go to stderr too.
inline std::optional<scenario::Scenario> loadScenarioOrReport(const std::string& path) {
  try {
    scenario::Scenario scenario = scenario::loadScenario(path);
    for (const std::string& warning : scenario.warnings) std::cerr << warning << "\n";
    return scenario;
  } catch (const scenario::ScenarioError& e) {
    for (const std::string& err : e.errors()) std::cerr << err << "\n";
    return std::nullopt;
  }
}

// Prints why perception could not find the scenario's target (scenario::targetPerceptionErrors) to
// stderr; true when there is a reason (the caller exits with 2).
inline bool reportPerceptionErrors(const scenario::Scenario& scenario) {
  const std::vector<std::string> errors = scenario::targetPerceptionErrors(scenario);
  for (const std::string& err : errors) std::cerr << err << "\n";
  return !errors.empty();
}

}  // namespace graspsim::runner
