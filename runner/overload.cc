#include "runner/overload.h"

#include <fmt/format.h>

#include <cmath>

#include "planner/kinematics.h"

namespace graspsim::runner {

OverloadWatch::OverloadWatch(const sim::Scene& scene)
    : robot_(planner::RobotModel::fromMujoco(scene)), limits_(scene.armTorqueLimits()) {}

std::string OverloadWatch::Overload::describe(const std::string& load) const {
  return fmt::format(
      "joint '{}' commanded {:.1f} N*m against its limit of {:.1f} N*m for {:.2f} s while the TCP fell {:.1f} mm "
      "behind its trajectory; {}",
      joint, torque, limit, saturated_for, lag * 1000, load);
}

std::optional<OverloadWatch::Overload> OverloadWatch::check(const sim::World& world,
                                                            const sim::Controller& controller, double now) {
  const sim::ArmVector& tau = controller.lastUnclampedTorque();
  int worst = -1;  // the joint furthest beyond its limit, relative to the limit
  double worst_ratio = 1.0;
  for (int i = 0; i < tau.size(); ++i) {
    const double ratio = std::abs(tau[i]) / limits_[i];
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      worst = i;
    }
  }
  if (worst < 0 || !controller.tracking()) {  // without a trajectory there is nothing to fall behind
    saturated_since_.reset();
    return std::nullopt;
  }
  if (!saturated_since_) saturated_since_ = now;
  const double saturated_for = now - *saturated_since_;
  if (saturated_for < kSaturatedFor) return std::nullopt;
  const Eigen::Vector3d p_desired = planner::tcpPose(robot_, controller.desiredQ(now)).translation();
  const double lag = (p_desired - world.tcpPose().translation()).norm();
  if (lag <= kTcpLag) return std::nullopt;
  return Overload{robot_.joints[worst].name, tau[worst], limits_[worst], saturated_for, lag};
}

}  // namespace graspsim::runner
