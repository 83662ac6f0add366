// Straight-line TCP motion (MoveIt's computeCartesianPath, MTC's CartesianPath): the TCP
// position moves linearly and its orientation by slerp from the start configuration's pose to a
// target pose, with analytic IK every few millimetres, each solution the one nearest the
// previous waypoint. The path stops at the first failure (no IK, an IK branch flip, an invalid
// waypoint or motion) and reports how much of it was achieved, so a caller can accept a partial
// path above a minimum fraction.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "planner/collision_checker.h"
#include "planner/robot_model.h"
#include "planner/arm_ik.h"

namespace graspsim::planner {

// Why a Cartesian path stopped (CartesianPathResult::comment has detail).
enum class CartesianStatus {
  kComplete,          // the whole path, fraction 1
  kNoIkSolution,      // no IK solution within the joint limits for the next waypoint
  kJump,              // the nearest IK solution is a jump in joint space (a branch flip)
  kWaypointInvalid,   // a waypoint is rejected by the validity checker
  kMotionInvalid,     // the joint motion between two waypoints is rejected
  kInvalidRequest,    // bad options
};
const char* cartesianStatusName(CartesianStatus status);

struct CartesianPathOptions {
  double max_step = 0.01;           // m of TCP translation between waypoints
  double max_rotation_step = 0.05;  // rad of TCP rotation between waypoints
  // Relative jump test (MoveIt's jump_threshold): a step whose joint-space distance (sum of the
  // joints' absolute changes) exceeds jump_threshold times the mean step so far is a jump.
  // 0 disables it.
  double jump_threshold = 3.0;
  double max_joint_step = 0.3;      // rad, any single joint between waypoints; 0 disables it
  // When set, every waypoint and the joint-space motion between waypoints (at most
  // motion_resolution rad per joint apart) must be valid.
  const ValidityChecker* checker = nullptr;
  double motion_resolution = 0.02;  // rad
};

struct CartesianPathResult {
  CartesianStatus status = CartesianStatus::kInvalidRequest;
  // Why it stopped, e.g. "IK jump at 42% of the path: joint 4 moves 2.81 rad"; empty when
  // complete.
  std::string comment;
  double fraction = 0.0;         // of the path achieved, in [0, 1]
  std::vector<ArmVector> path;   // start first, up to the last good waypoint
  bool complete() const { return status == CartesianStatus::kComplete; }
};

class CartesianPlanner {
 public:
  explicit CartesianPlanner(const RobotModel& model);

  // From q_start (its TCP pose is the line's start) to the TCP pose X_WT_goal.
  CartesianPathResult plan(const ArmVector& q_start, const Eigen::Isometry3d& X_WT_goal,
                           const CartesianPathOptions& options = {}) const;

  const RobotModel& model() const { return model_; }

 private:
  RobotModel model_;
  ArmIk ik_;  // asked for nearestTcp only, which draws no restarts
};

}  // namespace graspsim::planner
