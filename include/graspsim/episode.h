// One episode of a scenario for a seed: rendered, perceived, planned, executed at 1 kHz and
// judged, as `graspsim run` does it. The same scenario and seed give the same result.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <graspsim/scenario.h>

namespace graspsim {

// What happened, as result.json's "outcome" names it (README.md, "Outcomes").
enum class Outcome {
  kSuccess,
  kPerceptionMiss,
  kNoGrasp,
  kMissedGrasp,
  kSlipped,
  kDropped,
  kCollision,
  kIkFailed,
  kPlanningFailed,
  kDiverged,
  kTimeout,
  kPlaceFailed,
  kPluginError,
  kNotLifted,   // held within the slip limit, but not raised to success.min_lift
  kOverloaded,  // the arm's joints at their torque limits while the TCP fell behind its path
};
const char* outcomeName(Outcome outcome);  // "success", "perception_miss", ...

// Where a failure happened: "perception", "grasp", "ik", "planning", "control", "physics",
// "budget" or "observer"; with the reason ("no_ik_solution"), the stage's path
// ("pick/grasp/grasp pose IK") and what happened, for a person.
struct FailureCause {
  std::string layer, reason, stage, message;
};

struct RunOptions {
  bool oracle = false;  // the planner is told the truth instead of what perception found
  // When not empty: out_dir/result.json and the first capture's images (rgb.png, depth.png,
  // cloud.ply, overlay.png), as `graspsim run --out` writes them.
  std::string out_dir;
  bool images = true;     // with out_dir
  int record_every = 0;   // > 0, with out_dir: out_dir/recording, every K-th control step
  // Episode observers (<graspsim/observer.h>) besides the scenario's `observers:`, by their
  // registered names; a name nothing registered is an InputError.
  std::vector<std::string> observers;
};

struct EpisodeResult {
  std::string scenario;  // the scenario's file
  uint64_t seed = 0;
  Outcome outcome = Outcome::kSuccess;
  std::optional<FailureCause> failure;  // none: success
  double sim_time_s = 0.0, wall_time_s = 0.0;
  std::map<std::string, double> metrics;  // "lift_height_m", "max_slip_m", ...
  std::map<std::string, std::map<std::string, double>> plugins;  // each observer's metrics, by its name
  // What loading the robot model changed (defaults it filled in) and warnings of the run, as
  // `graspsim run` prints them.
  std::vector<std::string> notes;

  bool success() const { return outcome == Outcome::kSuccess; }
  const char* outcomeName() const { return graspsim::outcomeName(outcome); }
  std::string message() const { return failure ? failure->message : ""; }
  const std::string& toJson() const { return json_; }  // result.json, byte for byte

 private:
  friend EpisodeResult runEpisode(const Scenario&, uint64_t, const RunOptions&);
  std::string json_;
};

// Runs one episode. Throws InputError for bad input that only running finds (a target that
// perception cannot see, unless oracle; a scene that cannot be drawn or compiled; a task that
// cannot be built), std::runtime_error for files it cannot write. A failed episode is a result,
// not an exception.
EpisodeResult runEpisode(const Scenario& scenario, uint64_t seed, const RunOptions& options = {});

}  // namespace graspsim
