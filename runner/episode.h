// An episode: one scenario and seed in, its verdict out. The outcomes, the typed failure causes,
// the result and runEpisode, the one entry point of `graspsim run`, the batch runner and the
// tests.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/enum_names.h"
#include "perception/pipeline.h"
#include "runner/observer.h"
#include "scenario/scenario.h"
#include "sim/camera.h"

namespace graspsim::runner {

// Expected outcomes are values (the comment is the human-readable meaning).
enum class EpisodeOutcome {
  kSuccess,         // the target was lifted and held within the slip limit (and placed, if asked)
  kPerceptionMiss,  // perception found no object that can be the target
  kNoGrasp,         // perception found the target, but every grasp candidate was rejected
  kMissedGrasp,     // after closing, the pads do not both touch the target
  kSlipped,         // the target moved in the gripper beyond the limit during lift or hold
  kDropped,         // the target left the gripper during lift or hold
  kCollision,       // the robot touched something it must not (table, another object, itself)
  kIkFailed,        // no inverse-kinematics solution for a required pose
  kPlanningFailed,  // IK solutions exist, but no collision-free motion to them was found
  kDiverged,        // the simulation produced NaN/Inf or MuJoCo reported an instability
  kTimeout,         // the simulated or wall-clock time budget ran out
  kPlaceFailed,     // after release the target is not at the place pose, upright and free
  kPluginError,     // a plugin's detector or grasp generator threw or answered what is not valid
  // Appended, so that the public enum's values stay those of 0.1's first outcomes.
  kNotLifted,   // held within the slip limit, but not raised to success.min_lift
  kOverloaded,  // the arm's joints at their torque limits while the TCP fell behind its path
};
inline constexpr common::EnumNames<EpisodeOutcome, 15> kOutcomeNames{{
    {EpisodeOutcome::kSuccess, "success"},
    {EpisodeOutcome::kPerceptionMiss, "perception_miss"},
    {EpisodeOutcome::kNoGrasp, "no_grasp"},
    {EpisodeOutcome::kMissedGrasp, "missed_grasp"},
    {EpisodeOutcome::kSlipped, "slipped"},
    {EpisodeOutcome::kDropped, "dropped"},
    {EpisodeOutcome::kCollision, "collision"},
    {EpisodeOutcome::kIkFailed, "ik_failed"},
    {EpisodeOutcome::kPlanningFailed, "planning_failed"},
    {EpisodeOutcome::kDiverged, "diverged"},
    {EpisodeOutcome::kTimeout, "timeout"},
    {EpisodeOutcome::kPlaceFailed, "place_failed"},
    {EpisodeOutcome::kPluginError, "plugin_error"},
    {EpisodeOutcome::kNotLifted, "not_lifted"},
    {EpisodeOutcome::kOverloaded, "overloaded"},
}};
static_assert(common::coversInOrder(kOutcomeNames));
inline const char* outcomeName(EpisodeOutcome outcome) { return common::nameOf(kOutcomeNames, outcome); }

// The layer of the pipeline a failure belongs to.
enum class FailureLayer {
  kPerception,  // the camera and the perception pipeline
  kGrasp,       // grasp candidates for the detected target
  kIk,          // inverse kinematics of a required pose
  kPlanning,    // motion planning and the task stage machine
  kControl,     // executing a plan: the robot touched what the plan did not allow
  kPhysics,     // the physical checks: grasp, hold, place; or the simulation itself
  kBudget,      // the simulated or wall-clock time budget of the episode
  kObserver,    // an episode observer's measurement (a plugin's), not the grasp
};
inline constexpr common::EnumNames<FailureLayer, 8> kLayerNames{{
    {FailureLayer::kPerception, "perception"},
    {FailureLayer::kGrasp, "grasp"},
    {FailureLayer::kIk, "ik"},
    {FailureLayer::kPlanning, "planning"},
    {FailureLayer::kControl, "control"},
    {FailureLayer::kPhysics, "physics"},
    {FailureLayer::kBudget, "budget"},
    {FailureLayer::kObserver, "observer"},
}};
static_assert(common::coversInOrder(kLayerNames));
inline const char* layerName(FailureLayer layer) { return common::nameOf(kLayerNames, layer); }

// Why an episode failed, as a code. Each reason belongs to one layer and gives one outcome.
enum class FailureReason {
  kNoTargetDetected,  // perception: no detection is the target          -> perception_miss
  kNoGraspCandidate,  // grasp: every candidate of the target rejected   -> no_grasp
  kNoIkSolution,      // ik: a pose generator found no solution at all   -> ik_failed
  kNoMotionPlan,      // planning: no collision-free motion was found    -> planning_failed
  kPlanningTimeout,   // planning: the planning budget ran out first     -> planning_failed
  kUnplannedContact,  // control: a contact the plan did not allow       -> collision
  kOverloaded,        // control: torques at their limits, the TCP behind -> overloaded
  kPadsMissed,        // physics: after closing, not both pads on it     -> missed_grasp
  kSlipped,           // physics: moved in the gripper beyond the limit  -> slipped
  kNotLifted,         // physics: held, but below success.min_lift       -> not_lifted
  kDropped,           // physics: no longer between both pads            -> dropped
  kNotPlaced,         // physics: not at the place pose, upright, free   -> place_failed
  kDiverged,          // physics: NaN/Inf or a MuJoCo instability        -> diverged
  kSimTimeBudget,     // budget: the simulated time ran out              -> timeout
  kWallTimeBudget,    // budget: the wall-clock time ran out             -> timeout
  // A plugin's extension threw or answered what is not valid            -> plugin_error
  kDetectorError,        // perception: the detector
  kGraspGeneratorError,  // grasp: the grasp generator
  kStageError,           // planning: a stage of a plugin's type in the task tree
  kObserverError,        // observer: an episode observer
};
// Each reason's name, layer and outcome, in declaration order: one table, read by the three
// functions below.
struct FailureReasonInfo {
  FailureReason reason;
  const char* name;
  FailureLayer layer;
  EpisodeOutcome outcome;
};
inline constexpr std::array<FailureReasonInfo, 19> kFailureReasons{{
    {FailureReason::kNoTargetDetected, "no_target_detected", FailureLayer::kPerception,
     EpisodeOutcome::kPerceptionMiss},
    {FailureReason::kNoGraspCandidate, "no_grasp_candidate", FailureLayer::kGrasp, EpisodeOutcome::kNoGrasp},
    {FailureReason::kNoIkSolution, "no_ik_solution", FailureLayer::kIk, EpisodeOutcome::kIkFailed},
    {FailureReason::kNoMotionPlan, "no_motion_plan", FailureLayer::kPlanning, EpisodeOutcome::kPlanningFailed},
    {FailureReason::kPlanningTimeout, "planning_timeout", FailureLayer::kPlanning, EpisodeOutcome::kPlanningFailed},
    {FailureReason::kUnplannedContact, "unplanned_contact", FailureLayer::kControl, EpisodeOutcome::kCollision},
    {FailureReason::kOverloaded, "overloaded", FailureLayer::kControl, EpisodeOutcome::kOverloaded},
    {FailureReason::kPadsMissed, "pads_missed", FailureLayer::kPhysics, EpisodeOutcome::kMissedGrasp},
    {FailureReason::kSlipped, "slipped", FailureLayer::kPhysics, EpisodeOutcome::kSlipped},
    {FailureReason::kNotLifted, "not_lifted", FailureLayer::kPhysics, EpisodeOutcome::kNotLifted},
    {FailureReason::kDropped, "dropped", FailureLayer::kPhysics, EpisodeOutcome::kDropped},
    {FailureReason::kNotPlaced, "not_placed", FailureLayer::kPhysics, EpisodeOutcome::kPlaceFailed},
    {FailureReason::kDiverged, "diverged", FailureLayer::kPhysics, EpisodeOutcome::kDiverged},
    {FailureReason::kSimTimeBudget, "sim_time_budget", FailureLayer::kBudget, EpisodeOutcome::kTimeout},
    {FailureReason::kWallTimeBudget, "wall_time_budget", FailureLayer::kBudget, EpisodeOutcome::kTimeout},
    {FailureReason::kDetectorError, "plugin_error", FailureLayer::kPerception, EpisodeOutcome::kPluginError},
    {FailureReason::kGraspGeneratorError, "plugin_error", FailureLayer::kGrasp, EpisodeOutcome::kPluginError},
    {FailureReason::kStageError, "plugin_error", FailureLayer::kPlanning, EpisodeOutcome::kPluginError},
    {FailureReason::kObserverError, "plugin_error", FailureLayer::kObserver, EpisodeOutcome::kPluginError},
}};
constexpr bool reasonsInOrder() {
  for (std::size_t i = 0; i < kFailureReasons.size(); ++i) {
    if (static_cast<std::size_t>(kFailureReasons[i].reason) != i) return false;
  }
  return static_cast<std::size_t>(FailureReason::kObserverError) + 1 == kFailureReasons.size();
}
static_assert(reasonsInOrder());
constexpr const FailureReasonInfo& infoOf(FailureReason reason) {
  return kFailureReasons[static_cast<std::size_t>(reason)];
}
constexpr const char* reasonName(FailureReason reason) { return infoOf(reason).name; }  // "no_target_detected"
constexpr FailureLayer layerOf(FailureReason reason) { return infoOf(reason).layer; }
constexpr EpisodeOutcome outcomeOf(FailureReason reason) { return infoOf(reason).outcome; }

struct FailureCause {
  FailureReason reason = FailureReason::kDiverged;
  std::string stage;    // path of the stage that failed ("pick/grasp pose IK", "approach", "hold")
  std::string message;  // what happened, for a person

  FailureLayer layer() const { return layerOf(reason); }
  EpisodeOutcome outcome() const { return outcomeOf(reason); }
  std::string text() const { return stage.empty() ? message : stage + ": " + message; }
  nlohmann::json toJson() const;  // layer, reason, stage, message
};

// One executed stage (simulated time).
struct ExecutedStage {
  std::string name;
  bool ok = true;
  double start_s = 0.0, end_s = 0.0;
  std::string comment;
};

// Where the planner's world model comes from.
enum class WorldSource {
  kPerception,   // the camera and the perception pipeline (runner/look, runner/world_model)
  kGroundTruth,  // the true objects and grasps generated on the true target ("oracle")
};

struct EpisodeOptions {
  bool capture = true;  // keep the first capture in the result (frame, has_frame)
  WorldSource world = WorldSource::kPerception;
  // Fault injection, for tests: a NaN force in this control step of the episode (counted from
  // 1 over all its segments); the episode must end `diverged`, naming the step.
  std::optional<long> fault_nan_step = std::nullopt;
  // Sees the episode as it runs (record/'s recorder); not owned.
  EpisodeObserver* observer = nullptr;
};

struct EpisodeResult {
  std::string scenario;  // path
  uint64_t seed = 0;
  std::optional<FailureCause> failure;  // none: success
  double sim_time_s = 0.0, wall_time_s = 0.0;
  std::map<std::string, double> timings_ms;  // per activity, and "total"
  std::map<std::string, double> metrics;     // lift height, slip, ...
  // Each episode observer's metrics (runner/plugin_observers): {NAME: {metric: value}}; in
  // result.json as "plugins" when the scenario names observers.
  std::map<std::string, std::map<std::string, double>> plugins;
  std::vector<ExecutedStage> stages;
  std::vector<double> final_qpos;
  bool has_frame = false;
  sim::RgbdFrame frame;  // the start-of-episode capture, when has_frame
  // What perception found in `frame` (for the overlay of the first capture); none for the
  // ground-truth world, or without has_frame.
  std::optional<perception::PerceptionResult> first_seen;
  // The task tree of the last plan (planner::task::StageReport::toJson) and its indented text,
  // the last look's world model (perception's findings and their error against the truth), and
  // each attempt's outcome and failure.
  nlohmann::json task, perception, attempts;
  std::string task_text;
  // What loading the robot model changed (sim::Scene::notes): printed by the CLI, and in
  // result.json when there are any.
  std::vector<std::string> model_notes;

  bool success() const { return !failure; }
  EpisodeOutcome outcome() const { return failure ? failure->outcome() : EpisodeOutcome::kSuccess; }
  std::string message() const { return failure ? failure->text() : ""; }  // empty on success
};

// For a process that runs many episodes (a batch worker, a benchmark loop): keep freed heap
// memory instead of returning it to the kernel. Each episode allocates and frees the same large
// buffers (MuJoCo's arenas, the renderer's frames); with glibc's adaptive defaults some processes
// give them back and page-fault them in again every episode, which made episodes up to twice as
// slow on a VM, varying from one process to the next (bench/RESULTS.md).
void keepFreedMemory();

// result.json content; with_timings = false drops the wall-clock figures (for comparisons).
nlohmann::json toJson(const EpisodeResult& result, bool with_timings = true);

}  // namespace graspsim::runner
