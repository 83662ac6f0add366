// Whether the arm can carry out what it is told: the control layer's own check. An arm is
// overloaded when a joint's commanded torque stays beyond its actuator's limit (the controller
// clamps it there) while the TCP falls behind where the trajectory has it: a load beyond the
// arm, not a grasp that gave way. Brief saturation at an acceleration peak, which the PD catches
// up on, is not.
#pragma once

#include <optional>
#include <string>

#include "planner/robot_model.h"
#include "sim/controller.h"
#include "sim/scene.h"

namespace graspsim::runner {

class OverloadWatch {
 public:
  // Saturated this long without a break (s), and the TCP this far behind (m), is an overload.
  static constexpr double kSaturatedFor = 0.1, kTcpLag = 0.01;

  explicit OverloadWatch(const sim::Scene& scene);

  struct Overload {
    std::string joint;          // the joint furthest beyond its limit, relative to the limit
    double torque, limit;       // N*m: commanded, and the actuator's limit
    double saturated_for, lag;  // s, m
    // "joint 'shoulder_lift' commanded ... behind its trajectory; " + load
    std::string describe(const std::string& load) const;
  };

  // After each control step at simulated time `now`: the overload, or nullopt. Computes the
  // TCP's lag only while a joint is saturated, so it costs a few comparisons per step otherwise.
  std::optional<Overload> check(const sim::World& world, const sim::Controller& controller, double now);

 private:
  planner::RobotModel robot_;
  sim::ArmVector limits_;
  std::optional<double> saturated_since_;  // the simulated time the current saturation began
};

}  // namespace graspsim::runner
