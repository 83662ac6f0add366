// A grasp without a planner, for the tests of the executor and the judge: the bundled UR5e at
// home (its tool pointing down) over a small table raised so that a short can standing on it sits
// between the open fingers, its centre at the TCP. Closing the gripper grasps it; the wrist
// joints bent by the same angle in opposite senses lift or lower the TCP with the tool still
// vertical (UR shoulder lift, elbow and wrist 1 turn about parallel axes).
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "scenario/sample.h"
#include "sim/controller.h"
#include "sim/scene.h"
#include "sim/test_scenes.h"

namespace graspsim::runner::testing {

// The can: 30 mm radius (the pads close to 60 mm), 70 mm tall: it reaches 35 mm either side of
// the TCP, past the fingertips (25 mm beyond the TCP) and short of the palm (45 mm behind it).
inline constexpr double kCanRadius = 0.03, kCanHeight = 0.07;

// The TCP at home, from a scene without objects.
inline Eigen::Isometry3d homeTcp() {
  static const Eigen::Isometry3d X_WT = [] {
    const scenario::Scenario s = sim::testing::basicScenario();
    sim::World world(sim::Scene::compile(sim::testing::instanceOf(s, {})));
    world.forward();
    return world.tcpPose();
  }();
  return X_WT;
}

// basicScenario with a 30 x 30 cm table under the TCP whose top is the can's bottom.
inline scenario::Scenario graspScenario() {
  scenario::Scenario s = sim::testing::basicScenario();
  const Eigen::Vector3d p = homeTcp().translation();
  s.table.center_xy = {p.x(), p.y()};
  s.table.size = {0.3, 0.3};
  s.table.height = p.z() - kCanHeight / 2;
  return s;
}

// The can standing on the table, its axis `offset` (world) from the TCP's.
inline scenario::ObjectInstance canAt(const scenario::Scenario& s, const Eigen::Vector2d& offset = {0, 0},
                                      double mass = 0.3) {
  const Eigen::Vector3d p = homeTcp().translation();
  scenario::ObjectInstance can =
      sim::testing::cylinder("can", p.x() + offset.x(), p.y() + offset.y(), kCanRadius, kCanHeight, mass);
  can.X_WO.translation().z() = s.table.height + kCanHeight / 2;
  return can;
}

// Home with shoulder lift turned by `angle` and wrist 1 back by as much: the TCP moves up or down
// (see liftAngle), the tool still pointing down.
inline sim::ArmVector homeShifted(const scenario::Scenario& s, double angle) {
  sim::ArmVector q(6);
  for (int i = 0; i < 6; ++i) q[i] = s.robot.home[static_cast<size_t>(i)];
  q[1] += angle;
  q[3] -= angle;
  return q;
}

// The arm angle that raises the TCP (its sign depends on the arm's conventions): measured once.
inline double liftAngle(double magnitude) {
  static const double sign = [] {
    const scenario::Scenario s = graspScenario();
    sim::World world(sim::Scene::compile(sim::testing::instanceOf(s, {})));
    world.setArmQ(homeShifted(s, 0.1));
    world.forward();
    return world.tcpPose().translation().z() > homeTcp().translation().z() ? 1.0 : -1.0;
  }();
  return sign * magnitude;
}

}  // namespace graspsim::runner::testing
