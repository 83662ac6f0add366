// Joint-space motion planning with OMPL over the CollisionChecker: selectable planners, a time
// budget, shortcutting, motion validation by a bound on how far any robot point moves, and
// seeding that makes a query's result depend on its seed alone (not on earlier queries).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "planner/collision_checker.h"
#include "planner/arm_ik.h"

namespace graspsim::planner {

// Expected outcomes of a query (the comment is the meaning; PlanResult::message has detail).
enum class PlanStatus {
  kSuccess,            // a collision-free path from start to goal
  kStartInCollision,   // the start configuration is invalid
  kGoalInCollision,    // the goal configuration is invalid
  kTimeout,            // no path within the time budget
  kApproximate,        // only a path that ends short of the goal (not returned as a solution)
  kInvalidRequest,     // unknown planner name or bad options
  kNoIk,               // a pose goal that no configuration reaches (out of reach, joint limits)
  kPathInCollision,    // joint interpolation: the straight joint-space path is not free
};
const char* planStatusName(PlanStatus status);

struct PlannerOptions {
  std::string planner = "RRTConnect";  // RRTConnect, RRTstar, PRM, BiTRRT, KPIECE1
  double time_budget_s = 2.0;
  bool simplify = true;                // shortcutting + smoothing within the remaining budget
  // Motion validation: no robot point moves more than this between two checked states (m).
  // The bound is conservative (it sums each joint's worst-case reach), so real motions between
  // checks are smaller still.
  double max_point_motion = 0.01;
  // When > 0, the final path is verified again with this finer bound and replanned on failure.
  double verify_point_motion = 0.0;
  uint64_t seed = 1;
};

struct PlanResult {
  PlanStatus status = PlanStatus::kTimeout;
  std::string message;           // e.g. "start in collision: 'wrist_3_link' vs 'table'"
  std::vector<ArmVector> path;   // waypoints, start first, goal last (on success)
  double planning_time_s = 0.0;
  bool ok() const { return status == PlanStatus::kSuccess; }
};

// Upper bounds on how far any robot point moves per radian of each joint (m/rad): the chain
// length from the joint to each body beyond it plus the body's geometry, from the model.
ArmVector pointMotionPerRadian(const sim::Scene& scene);

// The number of equal steps from `from` to `to` so that no robot point moves more than
// max_point_motion, given the per-joint bounds `reach` (m/rad).
int motionSteps(const ArmVector& from, const ArmVector& to, const ArmVector& reach, double max_point_motion);

class MotionPlanner {
 public:
  // Plans in `scene`'s joint limits; `checker` decides validity (usually a CollisionChecker of
  // the same scene).
  MotionPlanner(const sim::Scene& scene, const ValidityChecker& checker);
  explicit MotionPlanner(const CollisionChecker& checker) : MotionPlanner(checker.scene(), checker) {}

  PlanResult plan(const ArmVector& start, const ArmVector& goal, const PlannerOptions& options) const;
  // To a TCP pose: plans to the collision-free IK solutions nearest the start first, each with
  // an equal share of what is left of one time budget. kNoIk when no configuration reaches the
  // pose, kGoalInCollision when all that do collide.
  PlanResult planToPose(const ArmVector& start, const Eigen::Isometry3d& X_WT, const ArmIk& ik,
                        const PlannerOptions& options) const;
  // Joint interpolation (MTC's JointInterpolationPlanner) for short moves in free space: the
  // straight line in joint space, checked so that no robot point moves more than
  // max_point_motion between checks; kPathInCollision, naming the contact, when it is not free.
  PlanResult interpolate(const ArmVector& start, const ArmVector& goal, double max_point_motion = 0.005) const;
  // Every state along the polyline at the given point-motion bound is valid.
  bool pathIsValid(const std::vector<ArmVector>& path, double max_point_motion,
                   std::string* why = nullptr) const;

 private:
  const sim::Scene& scene_;
  const ValidityChecker& checker_;
  ArmVector reach_;  // pointMotionPerRadian of the planning scene
};

}  // namespace graspsim::planner
