#include "planner/cartesian_path.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "planner/kinematics.h"

namespace graspsim::planner {

const char* cartesianStatusName(CartesianStatus status) {
  switch (status) {
    case CartesianStatus::kComplete: return "complete";
    case CartesianStatus::kNoIkSolution: return "no_ik_solution";
    case CartesianStatus::kJump: return "jump";
    case CartesianStatus::kWaypointInvalid: return "waypoint_invalid";
    case CartesianStatus::kMotionInvalid: return "motion_invalid";
    case CartesianStatus::kInvalidRequest: return "invalid_request";
  }
  return "unknown";
}

namespace {

// The straight line from X_WT_a to X_WT_b: position linear, orientation by slerp.
class PoseLine {
 public:
  PoseLine(const Eigen::Isometry3d& X_WT_a, const Eigen::Isometry3d& X_WT_b)
      : p_a_(X_WT_a.translation()), p_b_(X_WT_b.translation()),
        R_a_(X_WT_a.linear()), R_b_(X_WT_b.linear()) {}

  double length() const { return (p_b_ - p_a_).norm(); }          // m
  double angle() const { return R_a_.angularDistance(R_b_); }      // rad

  Eigen::Isometry3d at(double s) const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = R_a_.slerp(s, R_b_).toRotationMatrix();
    X.translation() = p_a_ + s * (p_b_ - p_a_);
    return X;
  }

 private:
  Eigen::Vector3d p_a_, p_b_;
  Eigen::Quaterniond R_a_, R_b_;
};

std::string atPercent(const char* what, double s) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%s at %.0f%% of the path", what, 100 * s);
  return buffer;
}

// Empty when the step from q_prev to q is no jump; otherwise what the jump is. mean_step is the
// mean joint-space distance of the steps so far (0 before the first).
std::string jumpOf(const ArmVector& q_prev, const ArmVector& q, double mean_step,
                   const CartesianPathOptions& options) {
  char buffer[96];
  const ArmVector delta = (q - q_prev).cwiseAbs();
  int joint = 0;
  const double largest = delta.maxCoeff(&joint);
  if (options.max_joint_step > 0 && largest > options.max_joint_step) {
    std::snprintf(buffer, sizeof buffer, ": joint %d moves %.3f rad (limit %.3f)", joint + 1,
                  largest, options.max_joint_step);
    return buffer;
  }
  const double step = delta.sum();
  if (options.jump_threshold > 0 && mean_step > 0 && step > options.jump_threshold * mean_step) {
    std::snprintf(buffer, sizeof buffer, ": step %.3f rad is %.1f times the mean %.3f rad", step,
                  step / mean_step, mean_step);
    return buffer;
  }
  return {};
}

// Empty when every configuration strictly between q_a and q_b (at most `resolution` rad per
// joint apart) is valid; otherwise the checker's reason.
std::string invalidMotion(const ArmVector& q_a, const ArmVector& q_b,
                          const CartesianPathOptions& options) {
  const double largest = (q_b - q_a).cwiseAbs().maxCoeff();
  const int n = std::max(1, static_cast<int>(std::ceil(largest / options.motion_resolution)));
  std::string why;
  for (int k = 1; k < n; ++k) {
    const ArmVector q = q_a + (q_b - q_a) * (static_cast<double>(k) / n);
    if (!options.checker->isValid(q, &why)) return why.empty() ? "invalid" : why;
  }
  return {};
}

bool validOptions(const CartesianPathOptions& o) {
  return o.max_step > 0 && o.max_rotation_step > 0 && o.jump_threshold >= 0 &&
         o.max_joint_step >= 0 && o.motion_resolution > 0;
}

CartesianPathResult stopped(CartesianPathResult result, CartesianStatus status,
                            std::string comment, double fraction) {
  result.status = status;
  result.comment = std::move(comment);
  result.fraction = fraction;
  return result;
}

}  // namespace

CartesianPlanner::CartesianPlanner(const RobotModel& model) : model_(model), ik_(model, /*restart_seed=*/0) {}

CartesianPathResult CartesianPlanner::plan(const ArmVector& q_start,
                                           const Eigen::Isometry3d& X_WT_goal,
                                           const CartesianPathOptions& options) const {
  CartesianPathResult result;
  if (!validOptions(options)) {
    return stopped(std::move(result), CartesianStatus::kInvalidRequest,
                   "steps, thresholds and resolution must be positive", 0.0);
  }
  result.path.push_back(q_start);
  std::string why;
  if (options.checker != nullptr && !options.checker->isValid(q_start, &why)) {
    return stopped(std::move(result), CartesianStatus::kWaypointInvalid,
                   "start invalid: " + why, 0.0);
  }
  const PoseLine line(tcpPose(model_, q_start), X_WT_goal);
  const int n = std::max({1, static_cast<int>(std::ceil(line.length() / options.max_step)),
                          static_cast<int>(std::ceil(line.angle() / options.max_rotation_step))});
  result.path.reserve(n + 1);
  double distance_so_far = 0.0;  // sum of the joint-space step distances
  for (int k = 1; k <= n; ++k) {
    const double s = static_cast<double>(k) / n, s_done = static_cast<double>(k - 1) / n;
    const ArmVector& q_prev = result.path.back();
    const std::optional<ArmVector> next = ik_.nearestTcp(line.at(s), q_prev);
    if (!next) {
      return stopped(std::move(result), CartesianStatus::kNoIkSolution,
                     atPercent("no IK solution", s), s_done);
    }
    const ArmVector q = *next;  // nearest to the previous waypoint
    const std::string jump = jumpOf(q_prev, q, k > 1 ? distance_so_far / (k - 1) : 0.0, options);
    if (!jump.empty()) {
      return stopped(std::move(result), CartesianStatus::kJump, atPercent("IK jump", s) + jump, s_done);
    }
    if (options.checker != nullptr) {
      if (!options.checker->isValid(q, &why)) {
        return stopped(std::move(result), CartesianStatus::kWaypointInvalid,
                       atPercent("waypoint in collision", s) + ": " + why, s_done);
      }
      why = invalidMotion(q_prev, q, options);
      if (!why.empty()) {
        return stopped(std::move(result), CartesianStatus::kMotionInvalid,
                       atPercent("motion in collision", s) + ": " + why, s_done);
      }
    }
    distance_so_far += (q - q_prev).cwiseAbs().sum();
    result.path.push_back(q);
  }
  return stopped(std::move(result), CartesianStatus::kComplete, "", 1.0);
}

}  // namespace graspsim::planner
