#include "sim/scene.h"

#include <gtest/gtest.h>

#include "test_scenes.h"

namespace graspsim::sim {
namespace {

TEST(SceneTest, CompilesWithTheRobotAtHomeAndTheGripperOpen) {
  const Scenario s = testing::basicScenario();
  const auto scene = Scene::compile(testing::instanceOf(s, {testing::cylinder("can", 0.5, 0.0, 0.03, 0.12)}));
  World world(scene);
  for (int i = 0; i < kArmDof; ++i) EXPECT_DOUBLE_EQ(world.armQ()[i], s.robot.home[i]);
  EXPECT_NEAR(world.gripperWidth(), 0.085, 1e-12);
  EXPECT_NEAR(scene->maxGripperWidth(), 0.085, 1e-12);
  EXPECT_EQ(scene->armTorqueLimits(), (ArmVector() << 150, 150, 150, 28, 28, 28).finished());
  // The object stands on the table.
  EXPECT_NEAR(world.objectPose(0).translation().z(), 0.06, 1e-12);
  // Nothing touches at home: the arm is clear of the table, the object rests on it only.
  for (int c = 0; c < world.data()->ncon; ++c) {
    const mjContact& con = world.data()->contact[c];
    const int b1 = scene->model()->geom_bodyid[con.geom1], b2 = scene->model()->geom_bodyid[con.geom2];
    EXPECT_FALSE(scene->isRobotBody(b1) || scene->isRobotBody(b2))
        << mj_id2name(scene->model(), mjOBJ_GEOM, con.geom1) << " vs "
        << mj_id2name(scene->model(), mjOBJ_GEOM, con.geom2);
  }
}

TEST(SceneTest, BasePoseComesFromTheScenario) {
  Scenario s = testing::basicScenario();
  s.robot.base_position = Eigen::Vector3d(0.1, -0.2, 0.0);
  s.robot.base_yaw_deg = 90;
  const auto scene = Scene::compile(testing::instanceOf(s, {}));
  World world(scene);
  const mjData* d = world.data();
  const int base = scene->ids().base_body;
  EXPECT_NEAR(d->xpos[3 * base + 0], 0.1, 1e-12);
  EXPECT_NEAR(d->xpos[3 * base + 1], -0.2, 1e-12);
  // Base x axis now points along world y.
  EXPECT_NEAR(d->xmat[9 * base + 3], 1.0, 1e-12);
}

TEST(SceneTest, MissingRobotModelIsASceneErrorNamingTheFile) {
  Scenario s = testing::basicScenario();
  s.robot.model = "/nonexistent/robot.xml";
  try {
    Scene::compile(testing::instanceOf(s, {}));
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.xml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace graspsim::sim
