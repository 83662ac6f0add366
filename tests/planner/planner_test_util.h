// Shared by the planner tests: the bundled robot in a scene built in code, and random
// configurations within its limits.
#pragma once

#include <memory>
#include <random>
#include <string>

#include "planner/robot_model.h"
#include "sim/scene.h"
#include "tests/sim/test_scenes.h"

namespace graspsim::planner::testing {

inline std::string urdfPath() { return std::string(GRASPSIM_SOURCE_DIR) + "/models/ur5e.urdf"; }

// The robot of sim::testing::basicScenario() (base yawed 180 deg, as in the bundled scenario),
// no objects. The scenario must outlive the scene's users, hence static.
inline std::shared_ptr<const sim::Scene> robotScene() {
  static const sim::Scenario scenario = sim::testing::basicScenario();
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

}  // namespace graspsim::planner::testing
