// Execution at 1 kHz with physical checks: follows trajectories, closes and opens the gripper,
// holds, and after each step checks for faults, unplanned contacts, an overload (runner/overload.h),
// slip and the time budgets.
// Each segment returns its failure (nullopt when it went as planned); the executor keeps the
// report of every stage it ran and the metrics it measured, for the episode's result.
#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "runner/episode.h"
#include "runner/overload.h"
#include "sim/controller.h"
#include "sim/scene.h"
#include "sim/trajectory.h"

namespace graspsim::runner {

// nullopt: the segment went as planned.
using SegmentResult = std::optional<FailureCause>;

class Executor {
 public:
  using Clock = std::chrono::steady_clock;
  // `target`: the scene object the fingers may touch and whose grasp is checked.
  // `observer` (may be null) sees every stage and control step.
  Executor(sim::World& world, sim::Controller& controller, const scenario::Scenario& sc, int target,
           Clock::time_point wall_start, EpisodeObserver* observer = nullptr);

  // Follows traj to its end plus `settle` seconds; while holding, the target must stay between
  // both pads and within the slip limit.
  SegmentResult follow(const sim::JointTrajectory& traj, const std::string& stage, double settle = 0.2);
  // Closes the gripper with the scenario's force until the fingers stop; both pads must touch
  // the target (missed_grasp otherwise). From then on the target is held.
  SegmentResult close(const std::string& stage);
  // Opens the gripper until the fingers stop; the target is no longer held.
  SegmentResult open(const std::string& stage);
  // Holds still for `seconds`, then judges the pick (runner/judge.h): held, within the slip
  // limit, lifted.
  SegmentResult holdAndJudge(double seconds, const std::string& stage);
  // After a release: judges the place (runner/judge.h).
  SegmentResult checkPlaced(const Eigen::Isometry3d& X_W_place, double tolerance, double max_tilt_deg,
                            const std::string& stage);

  // Fault injection (EpisodeOptions::fault_nan_step): a NaN force in control step `step`.
  void injectNanAtStep(long step) { nan_step_ = step; }

  // The simulated time; after a divergence (MuJoCo resets the state, time included) the time of
  // the step that diverged.
  double now() const { return diverged_at_ ? *diverged_at_ : world_.data()->time; }
  bool holding() const { return X_TO_.has_value(); }
  double controlMs() const { return control_ms_; }
  const std::vector<ExecutedStage>& stages() const { return stages_; }
  // What the executor measured since the last call (an attempt's metrics), and forgets it.
  std::map<std::string, double> takeMetrics() { return std::exchange(metrics_, {}); }

 private:
  void begin(const std::string& stage);
  SegmentResult finish(SegmentResult failure);
  SegmentResult fail(FailureReason reason, const std::string& message);
  // Steps until the fingers stop moving (or max_s passes).
  SegmentResult settleGripper(double max_s);
  std::string targetName() const;
  // What the arm carries, for an overload's message: the held target and its mass, or nothing.
  std::string load() const;
  // One control step and the checks that apply at every step.
  SegmentResult step();

  sim::World& world_;
  sim::Controller& controller_;
  const scenario::Scenario& sc_;
  int target_;
  EpisodeObserver* observer_;
  OverloadWatch overload_;
  Clock::time_point wall_start_, stage_clock_;
  std::vector<ExecutedStage> stages_;
  std::map<std::string, double> metrics_;
  std::optional<Eigen::Isometry3d> X_TO_;  // the target in the TCP frame while held
  double max_slip_ = 0.0, control_ms_ = 0.0, grasp_height_ = 0.0;
  long steps_ = 0;     // control steps of the episode so far
  long nan_step_ = -1;  // fault injection: the step that gets a NaN force, or none
  std::optional<double> diverged_at_;
};

// Closes an episode's result: the executor's stage reports, the simulated time, the final qpos,
// control, wall and total time.
void finishEpisode(const Executor& exec, const sim::World& world, Executor::Clock::time_point wall_start,
                   EpisodeResult& result);

}  // namespace graspsim::runner
