// Execution at 1 kHz with physical checks: follows trajectories, closes and opens the gripper,
// holds, and after each step checks for faults, unplanned contacts, slip and the time budgets.
// A failed check sets the episode's outcome and message and ends the segment (false).
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "sim/controller.h"
#include "sim/scene.h"
#include "sim/trajectory.h"
#include "tools/episode.h"

namespace graspsim::runner {

class Executor {
 public:
  using Clock = std::chrono::steady_clock;
  // `target`: the scene object the fingers may touch and whose grasp is checked.
  Executor(sim::World& world, sim::Controller& controller, const sim::Scenario& sc, int target,
           EpisodeResult& result, Clock::time_point wall_start);

  // Follows traj to its end plus `settle` seconds; while holding, the target must stay between
  // both pads and within the slip limit.
  bool follow(const sim::JointTrajectory& traj, const std::string& stage, double settle = 0.2);
  // Closes the gripper with the scenario's force until the fingers stop; both pads must touch
  // the target (missed_grasp otherwise). From then on the target is held.
  bool close(const std::string& stage);
  // Opens the gripper until the fingers stop; the target is no longer held.
  bool open(const std::string& stage);
  // Holds still for `seconds`.
  bool hold(double seconds, const std::string& stage);
  // After a release: the target is within `tolerance` of X_W_place (base centre), its axis
  // within max_tilt_deg of vertical, and no pad touches it (place_failed otherwise).
  bool checkPlaced(const Eigen::Isometry3d& X_W_place, double tolerance, double max_tilt_deg,
                   const std::string& stage);

  double now() const { return world_.data()->time; }
  bool holding() const { return X_TCP_O_.has_value(); }
  double maxSlip() const { return max_slip_; }             // since the last grasp
  double graspHeight() const { return grasp_height_; }     // target's z when last grasped, m
  double controlMs() const { return control_ms_; }

 private:
  void begin(const std::string& stage);
  bool finish(bool ok, const std::string& comment);
  bool fail(EpisodeOutcome outcome, const std::string& comment);
  // Steps until the fingers stop moving (or max_s passes).
  bool settleGripper(double max_s);
  std::string targetName() const;
  // One control step and the checks that apply at every step.
  bool step();

  sim::World& world_;
  sim::Controller& controller_;
  const sim::Scenario& sc_;
  int target_;
  EpisodeResult& result_;
  Clock::time_point wall_start_, stage_clock_;
  std::optional<Eigen::Isometry3d> X_TCP_O_;  // the target in the TCP frame while held
  double max_slip_ = 0.0, control_ms_ = 0.0, grasp_height_ = 0.0;
  long steps_ = 0;
};

}  // namespace graspsim::runner
