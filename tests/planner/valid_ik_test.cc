#include "planner/valid_ik.h"

#include <gtest/gtest.h>

#include "planner/kinematics.h"
#include "planner/planning_scene.h"
#include "planner/robot_model.h"
#include "scenario/scenario.h"

namespace graspsim::planner {
namespace {

class ValidIkTest : public ::testing::Test {
 protected:
  scenario::Scenario scenario_ = scenario::loadScenario("scenarios/pick_cylinder.yaml");
  CollisionChecker checker_{PlanningScene(scenario_, {})};
  const std::shared_ptr<const sim::Scene>& scene_ = checker_.planningScene().modelPtr();
  RobotModel model_ = RobotModel::fromMujoco(*scene_);
  ArmIk ik_{model_, 1};
};

TEST_F(ValidIkTest, KeepsOnlyCollisionFreeSolutionsNearestFirst) {
  // A TCP pose 6 cm above the table in front of the robot, tool pointing down: low enough that
  // some of the UR's eight solutions (elbow or shoulder down) put links into the table.
  ArmVector q(6);
  q << 0.2, -1.3, 1.6, -1.87, -1.5708, 0.0;
  Eigen::Isometry3d X_WT = tcpPose(model_, q);
  X_WT.translation().z() = 0.06;
  const ValidIkResult r = validIkSolutions(ik_, checker_, X_WT, q);
  ASSERT_TRUE(r.ok()) << r.comment;
  EXPECT_GT(r.kinematic_solutions, static_cast<int>(r.solutions.size()))
      << "some of the UR's solutions put the arm into the table";
  for (size_t k = 0; k < r.solutions.size(); ++k) {
    EXPECT_TRUE(checker_.isValid(r.solutions[k]));
    EXPECT_LT((tcpPose(model_, r.solutions[k]).translation() - X_WT.translation()).norm(), 1e-6);
    if (k > 0) {
      EXPECT_LE((r.solutions[k - 1] - q).norm(), (r.solutions[k] - q).norm()) << "nearest first";
    }
  }
}

TEST_F(ValidIkTest, PoseInsideTheTableHasSolutionsButNoneValid) {
  ArmVector q(6);
  q << 0.2, -1.3, 1.6, -1.87, -1.5708, 0.0;
  Eigen::Isometry3d X_WT = tcpPose(model_, q);
  X_WT.translation().z() = -0.05;  // 5 cm into the table top
  const ValidIkResult r = validIkSolutions(ik_, checker_, X_WT, q);
  EXPECT_GT(r.kinematic_solutions, 0);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.comment.find("in collision"), std::string::npos) << r.comment;
  EXPECT_NE(r.comment.find("'table'"), std::string::npos) << r.comment;
}

TEST_F(ValidIkTest, OutOfReachSaysSo) {
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  X_WT.translation() << 2.0, 0.0, 0.3;
  const ValidIkResult r = validIkSolutions(ik_, checker_, X_WT, ArmVector::Zero(6));
  EXPECT_EQ(r.kinematic_solutions, 0);
  EXPECT_NE(r.comment.find("out of reach"), std::string::npos) << r.comment;
}

}  // namespace
}  // namespace graspsim::planner
