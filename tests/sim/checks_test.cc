#include "sim/checks.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mujoco_warnings.h"
#include "sim/controller.h"
#include "test_scenes.h"

namespace graspsim::sim {

using scenario::ObjectInstance;
using scenario::Scenario;
namespace {

class ChecksTest : public ::testing::Test {
 protected:
  Scenario scenario_ = testing::basicScenario();
  // A short can: at home the tool points down, so the can's axis is the tool axis and it must
  // fit between the palm and the fingertips.
  std::shared_ptr<const Scene> scene_ =
      Scene::compile(testing::instanceOf(scenario_, {testing::cylinder("can", 0.5, 0.1, 0.03, 0.03)}));
};

TEST_F(ChecksTest, HealthyWorldHasNoFault) {
  World world(scene_);
  Controller controller(*scene_);
  controller.hold(world.armQ());
  for (int k = 0; k < 100; ++k) controlStep(world, controller);
  EXPECT_EQ(simulationFault(world), "");
  EXPECT_EQ(unexpectedRobotContact(world, -1), "");
}

TEST_F(ChecksTest, NonFiniteVelocityIsAFaultEvenAfterMujocoResetsTheState) {
  World world(scene_);
  world.data()->qvel[scene_->ids().arm_dof[2]] = NAN;
  graspsim::testing::ExpectMujocoWarnings expected;
  mj_step(world.model(), world.data());  // MuJoCo warns and resets qpos/qvel to finite values
  EXPECT_EQ(expected.count(), 1);
  const std::string fault = simulationFault(world);
  EXPECT_NE(fault.find("bad qvel"), std::string::npos) << fault;
}

TEST_F(ChecksTest, ArmPushedIntoTheTableIsAnUnexpectedContactNamingTheTable) {
  World world(scene_);
  ArmVector q = world.armQ();
  q[1] = -0.57;  // shoulder lift 1 rad down from home: the wrist goes into the table top
  world.setArmQ(q);
  world.forward();
  const std::string contact = unexpectedRobotContact(world, -1);
  EXPECT_NE(contact.find("'table'"), std::string::npos) << contact;
}

TEST_F(ChecksTest, PadsClosedOnACylinderBothTouchIt) {
  World world(scene_);
  // Put the open gripper around the can: TCP at the can's axis, fingers closing along world y.
  ObjectInstance can = scene_->instance().objects[0];
  const Eigen::Isometry3d X_WT = world.tcpPose();
  mjData* d = world.data();
  const int qadr = scene_->ids().object_qpos[0];
  // Move the can (free joint: position then quaternion) to the TCP instead of moving the arm.
  d->qpos[qadr + 0] = X_WT.translation().x();
  d->qpos[qadr + 1] = X_WT.translation().y();
  d->qpos[qadr + 2] = X_WT.translation().z();
  world.forward();
  EXPECT_FALSE(padContacts(world, 0).left);
  // Hold the arm, close the gripper with 40 N and turn gravity off for the can's sake.
  mjModel* m_scratch = mj_copyModel(nullptr, scene_->model());
  m_scratch->opt.gravity[2] = 0;
  Controller controller(*scene_);
  controller.hold(world.armQ());
  controller.setGripper(GripperMode::kClose, 40);
  for (int k = 0; k < 500; ++k) {
    mj_step1(m_scratch, d);
    controller.update(d, d->ctrl);
    mj_step2(m_scratch, d);
  }
  mj_deleteModel(m_scratch);
  const PadContacts pads = padContacts(world, 0);
  EXPECT_TRUE(pads.both());
  EXPECT_NEAR(world.gripperWidth(), 2 * can.radius, 2e-3);
  EXPECT_EQ(unexpectedRobotContact(world, 0), "") << "the fingers may touch the grasped object";
  EXPECT_NE(unexpectedRobotContact(world, -1), "") << "but not when no object is allowed";
}

}  // namespace
}  // namespace graspsim::sim
