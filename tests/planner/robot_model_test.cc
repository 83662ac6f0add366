#include "planner/robot_model.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "planner/kinematics.h"
#include "planner_test_util.h"

namespace graspsim::planner {
namespace {

using testing::rotationDistance;
using testing::urdfPath;

TEST(RobotModelTest, FromMujocoHasTheSceneLimitsAndTheTcpBeyondTheFlange) {
  const auto scene = testing::robotScene();
  const RobotModel model = RobotModel::fromMujoco(*scene);
  EXPECT_EQ(model.lower_limits, scene->armLowerLimits());
  EXPECT_EQ(model.upper_limits, scene->armUpperLimits());
  EXPECT_EQ(model.velocity_limits, ArmVector::Constant(6, sim::kMaxJointVelocity));
  EXPECT_EQ(model.acceleration_limits, ArmVector::Constant(6, sim::kMaxJointAcceleration));
  EXPECT_EQ(model.joints[0].name, "shoulder_pan_joint");
  EXPECT_EQ(model.joints[5].name, "wrist_3_joint");
  EXPECT_TRUE(model.X_FT.isApprox(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.115)), 1e-12));
  EXPECT_TRUE(model.X_JF.isApprox(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.0996)), 1e-12));
  // The bundled scenario yaws the base by 180 deg.
  EXPECT_NEAR(model.X_WB.linear()(0, 0), -1.0, 1e-12);
}

TEST(RobotModelTest, FromUrdfReadsLimitsVelocitiesAndFrames) {
  const RobotModel model = RobotModel::fromUrdf(urdfPath(), "base_link", "tcp");
  EXPECT_EQ(model.joints[2].name, "elbow_joint");
  EXPECT_DOUBLE_EQ(model.lower_limits[2], -3.141593);
  EXPECT_DOUBLE_EQ(model.upper_limits[0], 6.283185);
  EXPECT_EQ(model.velocity_limits, ArmVector::Constant(6, 3.14));
  EXPECT_EQ(model.acceleration_limits, ArmVector::Constant(6, sim::kMaxJointAcceleration));
  EXPECT_TRUE(model.X_FT.isApprox(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.115)), 1e-12));
  EXPECT_TRUE(model.X_WB.isApprox(Eigen::Isometry3d::Identity()));
}

// URDF and MJCF are written separately from the same DH data: they must be the same robot.
TEST(RobotModelTest, UrdfAndMjcfAgreeOnForwardKinematics) {
  const auto scene = testing::robotScene();
  const RobotModel mjcf = RobotModel::fromMujoco(*scene);
  RobotModel urdf = RobotModel::fromUrdf(urdfPath(), "base_link", "tcp");
  urdf.X_WB = mjcf.X_WB;
  EXPECT_EQ(urdf.lower_limits, mjcf.lower_limits);
  EXPECT_EQ(urdf.upper_limits, mjcf.upper_limits);
  std::mt19937_64 rng(7);
  double worst_m = 0, worst_rad = 0;
  for (int n = 0; n < 1000; ++n) {
    const ArmVector q = testing::randomConfiguration(mjcf, rng);
    const ChainPoses a = forwardKinematics(mjcf, q), b = forwardKinematics(urdf, q);
    for (const auto& [X_a, X_b] :
         {std::pair{a.X_WF, b.X_WF}, std::pair{a.X_WT, b.X_WT}, std::pair{a.X_WJ[2], b.X_WJ[2]}}) {
      worst_m = std::max(worst_m, (X_a.translation() - X_b.translation()).norm());
      worst_rad = std::max(worst_rad, rotationDistance(X_a.linear(), X_b.linear()));
    }
  }
  EXPECT_LT(worst_m, 1e-6);
  EXPECT_LT(worst_rad, 1e-6);
  RecordProperty("worst_position_m", std::to_string(worst_m));
  std::printf("URDF vs MJCF over 1000 configurations: worst %.3g m, %.3g rad\n", worst_m,
              worst_rad);
}

std::string errorOf(const std::string& path, const std::string& base, const std::string& tip) {
  try {
    RobotModel::fromUrdf(path, base, tip);
  } catch (const RobotModelError& e) {
    return e.what();
  }
  return "no error";
}

TEST(RobotModelTest, UrdfErrorsNameTheFileAndTheProblem) {
  const std::string missing = errorOf("/nonexistent/arm.urdf", "base_link", "tcp");
  EXPECT_NE(missing.find("/nonexistent/arm.urdf"), std::string::npos) << missing;

  const std::string bad_path = ::testing::TempDir() + "broken.urdf";
  std::ofstream(bad_path) << "<robot name=\"x\"><link name=\"a\"></robot";
  const std::string broken = errorOf(bad_path, "base_link", "tcp");
  EXPECT_NE(broken.find(bad_path), std::string::npos) << broken;
  EXPECT_NE(broken.find("not a valid URDF"), std::string::npos) << broken;

  const std::string no_link = errorOf(urdfPath(), "base_link", "gripper");
  EXPECT_NE(no_link.find(urdfPath()), std::string::npos) << no_link;
  EXPECT_NE(no_link.find("'gripper'"), std::string::npos) << no_link;

  const std::string short_chain = errorOf(urdfPath(), "base_link", "wrist_2_link");
  EXPECT_NE(short_chain.find("5 revolute joints"), std::string::npos) << short_chain;
}

}  // namespace
}  // namespace graspsim::planner
