// Shared by the planner tests: the bundled robot in a scene built in code, and random
// configurations within its limits.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>

#include "planner/arm_ik.h"
#include "planner/kinematics.h"
#include "planner/robot_model.h"
#include "sim/scene.h"
#include "tests/sim/test_scenes.h"

namespace graspsim::planner::testing {

inline std::string urdfPath() { return std::string(GRASPSIM_SOURCE_DIR) + "/models/ur5e.urdf"; }

// The robot of sim::testing::basicScenario() (base yawed 180 deg, as in the bundled scenario),
// no objects. The scenario must outlive the scene's users, hence static.
inline std::shared_ptr<const sim::Scene> robotScene() {
  static const scenario::Scenario scenario = sim::testing::basicScenario();
  return sim::Scene::compile(sim::testing::instanceOf(scenario, {}));
}

inline ArmVector randomConfiguration(const RobotModel& model, std::mt19937_64& rng) {
  ArmVector q(model.dof());
  for (int i = 0; i < q.size(); ++i) {
    q[i] =
        std::uniform_real_distribution<double>(model.lower_limits[i], model.upper_limits[i])(rng);
  }
  return q;
}

// Angle of the rotation taking R_a to R_b, rad.
inline double rotationDistance(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  return Eigen::AngleAxisd(R_a.transpose() * R_b).angle();
}

// One IK query, checked: every solution reaches the pose within the default tolerances and the
// joint limits, nearer the seed first; with `twice`, asking again gives the same answers.
inline IkSolutions solveAndCheck(const ArmIk& ik, const RobotModel& model, const Eigen::Isometry3d& X_WT,
                                 const ArmVector& seed, bool twice) {
  const IkOptions tolerances;
  const IkSolutions solutions = ik.solveTcp(X_WT, seed);
  for (int k = 0; k < solutions.count; ++k) {
    EXPECT_EQ(solutions.q[k].size(), model.dof());
    const Eigen::Isometry3d X = tcpPose(model, solutions.q[k]);
    EXPECT_LT((X.translation() - X_WT.translation()).norm(), tolerances.position_tolerance);
    EXPECT_LT(rotationDistance(X.linear(), X_WT.linear()), tolerances.rotation_tolerance);
    EXPECT_TRUE(model.withinLimits(solutions.q[k]));
    if (k > 0) {
      EXPECT_LE((solutions.q[k - 1] - seed).norm(), (solutions.q[k] - seed).norm());
    }
  }
  if (twice) {
    const IkSolutions again = ik.solveTcp(X_WT, seed);
    EXPECT_EQ(again.count, solutions.count);
    for (int k = 0; k < std::min(again.count, solutions.count); ++k) EXPECT_EQ(again.q[k], solutions.q[k]);
  }
  return solutions;
}

}  // namespace graspsim::planner::testing
