// The subcommands' exit codes, and how bad input becomes exit code 2: a scenario's validation
// errors, a target perception cannot see, and the bad input that only running finds.
#pragma once

#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "runner/extensions.h"
#include "runner/payload_check.h"
#include "runner/task_builder.h"
#include "scenario/perception_checks.h"
#include "scenario/sample.h"
#include "scenario/scenario.h"
#include "sim/scene.h"

namespace graspsim::cli {

// 0 success (perceive: it ran; plan: all solved; batch: every episode ran; compare: no
// regression; lint: no errors), 1 the episode (a query) failed, compare found a regression or
// lint an error, 2 bad input or usage, 3 an internal error.
inline constexpr int kExitSuccess = 0, kExitFailed = 1, kExitBadInput = 2, kExitInternalError = 3;

// Loads a scenario; on validation errors, and for a detector or grasp generator it names that
// nothing registered (the plugins are loaded first), prints every one of them to stderr and
// returns nullopt (the caller exits with 2). Its warnings go to stderr too.
inline std::optional<scenario::Scenario> loadScenarioOrReport(const std::string& path) {
  try {
    scenario::Scenario scenario = scenario::loadScenario(path);
    for (const std::string& warning : scenario.warnings) std::cerr << warning << "\n";
    const std::vector<std::string> unregistered = runner::extensionNameErrors(scenario);
    for (const std::string& err : unregistered) std::cerr << err << "\n";
    if (!unregistered.empty()) return std::nullopt;
    return scenario;
  } catch (const scenario::ScenarioError& e) {
    for (const std::string& err : e.errors()) std::cerr << err << "\n";
    return std::nullopt;
  }
}

// runner::payloadWarnings, or none when the scene does not compile: that is the episode's
// error to report.
inline std::vector<std::string> payloadWarningsOf(const scenario::Scenario& scenario) {
  try {
    return runner::payloadWarnings(scenario);
  } catch (const std::exception&) {
    return {};
  }
}

// Prints why perception could not find the scenario's target (scenario::targetPerceptionErrors)
// to stderr; true when there is a reason (the caller exits with 2).
inline bool reportPerceptionErrors(const scenario::Scenario& scenario) {
  const std::vector<std::string> errors = scenario::targetPerceptionErrors(scenario);
  for (const std::string& err : errors) std::cerr << err << "\n";
  return !errors.empty();
}

// Runs `body`, and reports the bad input that only running it finds: a scene that cannot be
// sampled (scenario::SampleError) or compiled (sim::SceneError), a task that cannot be built
// (runner::TaskBuildError), and an argument the run refuses (std::invalid_argument: a scenario
// without a camera, a recording's stride), its message after `invalid_argument_prefix`. Each is
// printed to stderr, and the result is false (the caller exits with 2); anything else propagates.
template <class Body>
bool reportRunErrors(Body&& body, const std::string& invalid_argument_prefix = "") {
  try {
    body();
    return true;
  } catch (const scenario::SampleError& e) {
    std::cerr << e.what() << "\n";
  } catch (const sim::SceneError& e) {
    std::cerr << e.what() << "\n";
  } catch (const runner::TaskBuildError& e) {
    std::cerr << e.what() << "\n";
  } catch (const std::invalid_argument& e) {
    std::cerr << invalid_argument_prefix << e.what() << "\n";
  }
  return false;
}

}  // namespace graspsim::cli
