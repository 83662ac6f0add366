// The episode runner: one scenario + seed -> sample, compile, capture, plan the pick, execute
// it at 1 kHz with a physical check after each stage, and judge the outcome.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/camera.h"
#include "sim/scenario.h"

namespace graspsim::runner {

// Expected outcomes are values (the comment is the human-readable meaning).
enum class EpisodeOutcome {
  kSuccess,    // the target was lifted and held within the slip limit (and placed, if asked)
  kPerceptionMiss,  // perception found no object that can be the target
  kNoGrasp,    // perception found the target, but every grasp candidate was rejected
  kMissedGrasp,  // after closing, the pads do not both touch the target
  kSlipped,    // the target moved in the gripper beyond the limit during lift or hold
  kDropped,    // the target left the gripper during lift or hold
  kCollision,  // the robot touched something it must not (table, another object, itself)
  kIkFailed,   // no inverse-kinematics solution for a required pose
  kPlanningFailed,  // IK solutions exist, but no collision-free motion to them was found
  kDiverged,   // the simulation produced NaN/Inf or MuJoCo reported an instability
  kTimeout,    // the simulated or wall-clock time budget ran out
  kPlaceFailed,  // after release the target is not at the place pose, upright and free
};
const char* outcomeName(EpisodeOutcome outcome);

// The layer of the pipeline a failure belongs to.
enum class FailureLayer {
  kPerception,  // the camera and the perception pipeline
  kGrasp,       // grasp candidates for the detected target
  kIk,          // inverse kinematics of a required pose
  kPlanning,    // motion planning and the task stage machine
  kControl,     // executing a plan: the robot touched what the plan did not allow
  kPhysics,     // the physical checks: grasp, hold, place; or the simulation itself
  kBudget,      // the simulated or wall-clock time budget of the episode
};
const char* layerName(FailureLayer layer);  // "perception", "grasp", ...

// Why an episode failed, as a code. Each reason belongs to one layer and gives one outcome.
enum class FailureReason {
  kNoTargetDetected,  // perception: no detection is the target          -> perception_miss
  kNoGraspCandidate,  // grasp: every candidate of the target rejected   -> no_grasp
  kNoIkSolution,      // ik: a pose generator found no solution at all   -> ik_failed
  kNoMotionPlan,      // planning: no collision-free motion was found    -> planning_failed
  kPlanningTimeout,   // planning: the planning budget ran out first     -> planning_failed
  kUnplannedContact,  // control: a contact the plan did not allow       -> collision
  kPadsMissed,        // physics: after closing, not both pads on it     -> missed_grasp
  kSlipped,           // physics: moved in the gripper, or not lifted    -> slipped
  kDropped,           // physics: no longer between both pads            -> dropped
  kNotPlaced,         // physics: not at the place pose, upright, free   -> place_failed
  kDiverged,          // physics: NaN/Inf or a MuJoCo instability        -> diverged
  kSimTimeBudget,     // budget: the simulated time ran out              -> timeout
  kWallTimeBudget,    // budget: the wall-clock time ran out             -> timeout
};
const char* reasonName(FailureReason reason);  // "no_target_detected", ...
FailureLayer layerOf(FailureReason reason);
EpisodeOutcome outcomeOf(FailureReason reason);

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
struct StageReport {
  std::string name;
  bool ok = true;
  double start_s = 0.0, end_s = 0.0;
  std::string comment;
};

// A grasp as the executor needs it: the TCP pose at the grasp (z = approach direction,
// y = finger closing direction); the gripper approaches fully open.
struct GraspPose {
  Eigen::Isometry3d X_W_TCP = Eigen::Isometry3d::Identity();
};

// Side grasp of an upright cylinder from its true pose ("oracle"): approach horizontally toward
// the axis, from the robot's base turned by yaw_offset (rad) about the vertical, TCP 5 cm below the top (kept inside the body, and high
// enough that the wrist, level with the TCP, clears the table).
GraspPose oracleSideGrasp(const sim::ObjectInstance& object, const Eigen::Vector3d& p_W_base,
                          double table_height, double yaw_offset = 0.0);

struct EpisodeOptions {
  bool capture = true;  // render the scenario's first camera at the start
};

struct EpisodeResult {
  std::string scenario;  // path
  uint64_t seed = 0;
  std::optional<FailureCause> failure;  // none: success
  double sim_time_s = 0.0, wall_time_s = 0.0;
  std::map<std::string, double> timings_ms;  // per activity, and "total"
  std::map<std::string, double> metrics;     // lift height, slip, ...
  std::vector<StageReport> stages;
  std::vector<double> final_qpos;
  bool has_frame = false;
  sim::RgbdFrame frame;  // the start-of-episode capture, when has_frame
  // Stage-machine episodes: the task tree of the last plan (StageReport::toJson) and its
  // indented text, what perception found and how far off it was, and each attempt's outcome.
  nlohmann::json task, perception, attempts;
  std::string task_text;

  bool success() const { return !failure; }
  EpisodeOutcome outcome() const { return failure ? failure->outcome() : EpisodeOutcome::kSuccess; }
  std::string message() const { return failure ? failure->text() : ""; }  // empty on success
};

// Runs one oracle pick episode. Bad scenario data was rejected at load; a scene that cannot be
// sampled or compiled throws (sim::SampleError, sim::SceneError).
EpisodeResult runOraclePick(const sim::Scenario& scenario, uint64_t seed,
                            const EpisodeOptions& options = {});

// result.json content; with_timings = false drops the wall-clock figures (for comparisons).
nlohmann::json toJson(const EpisodeResult& result, bool with_timings = true);

}  // namespace graspsim::runner
