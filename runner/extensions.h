// An episode's extensions (include/graspsim/registry.h): fresh instances of the scenario's
// detector and grasp generator, and their calls, whose answers are checked before anything of
// the episode uses them. A call that throws or answers what is not valid is a PluginFailure,
// which the episode ends with (reason plugin_error, the extension point's layer).
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <graspsim/perception.h>
#include <graspsim/registry.h>

#include "extensions/plugins.h"
#include "planner/stages/robot_stages.h"
#include "runner/episode.h"
#include "scenario/scenario.h"

namespace graspsim::runner {

inline constexpr std::size_t kMaxGrasps = 24;  // best candidates handed to the planner

// A detector or grasp generator that threw or answered what is not valid; what() names it, who
// registered it and what it did.
class PluginFailure : public std::runtime_error {
 public:
  PluginFailure(FailureReason reason, const std::string& message) : std::runtime_error(message), reason_(reason) {}
  FailureReason reason() const { return reason_; }

 private:
  FailureReason reason_;
};

// Who an extension is, for its messages and for the line a crash in its code leaves.
struct ExtensionIdentity {
  std::string text;        // "the grasp generator 'rerank' (of /x/librerank.so)", "the grasp process 'python3 x.py'"
  std::string crash_name;  // "grasp generator 'rerank'"
  std::string origin;      // the plugin's file; empty for graspsim's own and for a process
  const char* failed = " threw: ";  // what its error's message follows
  static ExtensionIdentity registered(ExtensionKind kind, const std::string& name);
  static ExtensionIdentity process(const std::string& command);
};

// Runs a call into an extension: what it throws becomes a PluginFailure, and while a plugin's
// code runs a crash names it on stderr.
template <class Call>
auto guarded(const ExtensionIdentity& who, FailureReason reason, Call&& call) {
  std::optional<extensions::RunningPluginCode> running;
  if (!who.origin.empty()) running.emplace(who.crash_name, who.origin);
  try {
    return call();
  } catch (const PluginFailure&) {
    throw;
  } catch (const std::exception& e) {
    throw PluginFailure(reason, who.text + who.failed + e.what());
  } catch (...) {
    throw PluginFailure(reason, who.text + " threw something that is not a std::exception");
  }
}

// "file:line:column: error: 'perception.detector': no detector is registered as ..." for each
// name of the scenario's that nothing registered (load the plugins first).
std::vector<std::string> extensionNameErrors(const scenario::Scenario& scenario);

class EpisodeExtensions {
 public:
  // Throws std::invalid_argument with the first of extensionNameErrors. Each extension is made
  // at its first call (a factory that throws or makes nothing is that call's PluginFailure).
  explicit EpisodeExtensions(const scenario::Scenario& scenario);

  // The detector's detections, checked against the request's cloud.
  Detections detect(const DetectionRequest& request);
  // The generator's candidates, checked, best first (a stable sort by score), at most kMaxGrasps;
  // its notes in `notes`.
  std::vector<planner::stages::GraspOption> grasps(const GraspRequest& request, std::vector<std::string>& notes);

  const std::string& detectorName() const { return detector_name_; }
  const std::string& generatorName() const { return generator_name_; }

 private:
  std::string detector_name_, generator_name_;  // a process's is its command
  std::optional<scenario::PerceptionSpec::GraspProcess> process_;
  ExtensionIdentity detector_who_, generator_who_;
  std::unique_ptr<Detector> detector_;
  std::unique_ptr<GraspGenerator> generator_;
};

// Why `found` is not a valid answer for a cloud of `cloud_size` points ("object 2: 'cluster' is
// 5, but there are 3 clusters"); empty when it is.
std::string invalidDetections(const Detections& found, std::size_t cloud_size);
// Why candidate `index` is not valid; empty when it is.
std::string invalidCandidate(const GraspCandidate& candidate, std::size_t index);

}  // namespace graspsim::runner
