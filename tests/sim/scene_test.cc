#include "sim/scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_scenes.h"

namespace graspsim::sim {

using scenario::Scenario;
using scenario::parseScenario;
namespace {

TEST(SceneTest, CompilesWithTheRobotAtHomeAndTheGripperOpen) {
  const Scenario s = testing::basicScenario();
  const auto scene = Scene::compile(testing::instanceOf(s, {testing::cylinder("can", 0.5, 0.0, 0.03, 0.12)}));
  World world(scene);
  ASSERT_EQ(scene->armDof(), 6);
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(world.armQ()[i], s.robot.home[i]);
  EXPECT_NEAR(world.gripperWidth(), 0.085, 1e-12);
  EXPECT_NEAR(scene->maxGripperWidth(), 0.085, 1e-12);
  EXPECT_EQ(scene->armTorqueLimits(), (ArmVector(6) << 150, 150, 150, 28, 28, 28).finished());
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

// An object's friction is the friction of its contacts with the pads and the table: one explicit
// pair each, with the object's sliding friction and the pad's (or table's) other parameters,
// replacing MuJoCo's own contact of those geoms (whose pad friction 1 would win by priority).
TEST(SceneTest, ObjectFrictionSetsItsPadAndTableContacts) {
  const Scenario s = testing::basicScenario();
  const auto scene = Scene::compile(testing::instanceOf(s, {testing::cylinder("can", 0.5, 0.1, 0.03, 0.1, 0.3, 0.25)}));
  const mjModel* m = scene->model();
  const SceneIds& ids = scene->ids();
  ASSERT_EQ(m->npair, 3);
  for (int p = 0; p < m->npair; ++p) {
    EXPECT_EQ(m->pair_geom2[p], ids.object_geom[0]);
    EXPECT_EQ(m->pair_friction[5 * p + 0], 0.25);
    EXPECT_EQ(m->pair_friction[5 * p + 1], 0.25);
    const int other = m->pair_geom1[p];
    EXPECT_EQ(m->pair_solref[2 * p], m->geom_solref[2 * other]);  // the pad's stiffness stays the pad's
    EXPECT_EQ(m->pair_friction[5 * p + 2], m->geom_friction[3 * other + 1]);
  }
  for (int p = 0; p < m->npair; ++p) {  // MuJoCo orders the pairs by body: find the pads'
    if (m->pair_geom1[p] == ids.pad_left_geom || m->pair_geom1[p] == ids.pad_right_geom) {
      EXPECT_EQ(m->pair_solref[2 * p], 0.002);  // the tuned pads of models/ur5e_gripper.xml
      EXPECT_EQ(m->pair_dim[p], 4);
    }
  }
  // Resting on the table, the can's contacts with it are the pair's, each once.
  World world(scene);
  int table_contacts = 0;
  for (int c = 0; c < world.data()->ncon; ++c) {
    const mjContact& k = world.data()->contact[c];
    if ((k.geom1 == ids.table_geom && k.geom2 == ids.object_geom[0]) ||
        (k.geom2 == ids.table_geom && k.geom1 == ids.object_geom[0])) {
      ++table_contacts;
      EXPECT_EQ(k.friction[0], 0.25);
    }
  }
  EXPECT_GE(table_contacts, 1);
  EXPECT_LE(table_contacts, 4);  // MuJoCo's cylinder-box contacts, not doubled by the pair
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

// An object or camera named like a part of the robot or the scene ("repeated name in geom
// array", blamed on the robot model before, issue 16) is the scenario's error, at its line.
TEST(SceneTest, ANameTakenByTheRobotOrTheSceneIsAnErrorAtItsYamlLine) {
  std::stringstream text;
  text << std::ifstream(std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/pick_cylinder.yaml").rdbuf();
  const std::string original = text.str();
  for (const std::string name : {"table", "floor", "base_link", "shoulder_pan_joint", "finger_left_pad"}) {
    std::string yaml = original;
    yaml.replace(yaml.find("- name: can"), 11, "- name: " + name);
    yaml.replace(yaml.find("target: can"), 11, "target: " + name);
    const std::filesystem::path file = std::filesystem::path(GRASPSIM_SOURCE_DIR) / "scenarios" / "clash.yaml";
    const Scenario s = parseScenario(yaml, file.string());
    try {
      Scene::compile(sample(s, 1));
      ADD_FAILURE() << name << ": compiled";
    } catch (const SceneError& e) {
      const std::string expected = file.string() + ":22:5: error: object name '" + name + "' is also the name of";
      EXPECT_EQ(std::string(e.what()).rfind(expected, 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace graspsim::sim
