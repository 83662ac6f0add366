// A seven-joint arm (models/generic7r) through the planner's kinematics: the chain
// read from MuJoCo, its Jacobian, and numeric IK with the redundancy resolved towards the seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "planner/arm_ik.h"
#include "planner/dls_ik.h"
#include "planner/kinematics.h"
#include "planner_test_util.h"
#include "support/fixture_robots.h"

namespace graspsim::planner {
namespace {

const scenario::Scenario& scenario7() { return graspsim::testing::generic7rScenario(); }

double poseDifference(const Eigen::Isometry3d& X_a, const Eigen::Isometry3d& X_b) {
  return std::max((X_a.translation() - X_b.translation()).cwiseAbs().maxCoeff(),
                  (X_a.linear() - X_b.linear()).cwiseAbs().maxCoeff());
}

TEST(RedundantArmTest, TheSevenJointChainMatchesMujoco) {
  const auto scene = graspsim::testing::sceneOf(scenario7());
  ASSERT_EQ(scene->armDof(), 7);
  const RobotModel model = RobotModel::fromMujoco(*scene);
  ASSERT_EQ(model.dof(), 7);
  const mjModel* m = scene->model();
  mjData* d = mj_makeData(m);
  std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
  std::mt19937_64 rng(3);
  double worst_pose = 0, worst_jacobian = 0;
  for (int n = 0; n < 500; ++n) {
    const ArmVector q = testing::randomConfiguration(model, rng);
    ASSERT_EQ(q.size(), 7);
    for (int i = 0; i < 7; ++i) d->qpos[scene->ids().arm_qpos[i]] = q[i];
    mj_kinematics(m, d);
    mj_comPos(m, d);
    const ChainPoses poses = forwardKinematics(model, q);
    worst_pose = std::max(worst_pose, poseDifference(poses.X_WT, sim::sitePose(m, d, scene->ids().tcp_site)));
    worst_pose = std::max(worst_pose, poseDifference(poses.X_WF, sim::sitePose(m, d, scene->ids().flange_site)));
    mj_jacSite(m, d, jacp.data(), jacr.data(), scene->ids().tcp_site);
    const Jacobian J = tcpJacobian(model, poses);
    ASSERT_EQ(J.cols(), 7);
    for (int i = 0; i < 7; ++i) {
      for (int r = 0; r < 3; ++r) {
        worst_jacobian = std::max(worst_jacobian, std::abs(J(r, i) - jacp[r * m->nv + scene->ids().arm_dof[i]]));
        worst_jacobian = std::max(worst_jacobian, std::abs(J(r + 3, i) - jacr[r * m->nv + scene->ids().arm_dof[i]]));
      }
    }
  }
  mj_deleteData(d);
  EXPECT_LT(worst_pose, 1e-9);
  EXPECT_LT(worst_jacobian, 1e-9);
}

// The same arm as URDF (tools/make_robots.py writes both): seven revolute joints read, the same flange.
TEST(RedundantArmTest, TheUrdfOfTheArmHasTheSameKinematics) {
  const RobotModel mjcf = RobotModel::fromMujoco(*graspsim::testing::sceneOf(scenario7()));
  RobotModel urdf = RobotModel::fromUrdf(graspsim::testing::modelPath("generic7r/generic7r.urdf"), "base", "hand",
                                         "tool0");
  ASSERT_EQ(urdf.dof(), 7);
  urdf.X_WB = mjcf.X_WB;  // URDF has no world
  EXPECT_EQ(urdf.lower_limits, mjcf.lower_limits);
  EXPECT_EQ(urdf.upper_limits, mjcf.upper_limits);
  std::mt19937_64 rng(7);
  double worst = 0;
  for (int n = 0; n < 200; ++n) {
    const ArmVector q = testing::randomConfiguration(mjcf, rng);
    worst = std::max(worst, poseDifference(flangePose(urdf, q), flangePose(mjcf, q)));
  }
  EXPECT_LT(worst, 1e-9);
}

// Random reachable poses from random seeds: solved, within limits, the same answer twice.
TEST(RedundantArmTest, NumericIkReachesRandomPosesDeterministically) {
  const RobotModel model = RobotModel::fromMujoco(*graspsim::testing::sceneOf(scenario7()));
  const ArmIk ik(model, 1);
  EXPECT_FALSE(ik.analytic());
  EXPECT_NE(ik.numericReason().find("7 joints"), std::string::npos) << ik.numericReason();
  std::mt19937_64 rng(11);
  int solved = 0;
  for (int n = 0; n < 200; ++n) {
    const ArmVector q_true = testing::randomConfiguration(model, rng);
    const ArmVector seed = testing::randomConfiguration(model, rng);
    const Eigen::Isometry3d X_WT = tcpPose(model, q_true);
    solved += testing::solveAndCheck(ik, model, X_WT, seed, n < 10).count > 0;
  }
  std::printf("numeric IK on generic7r: %d of 200 random poses solved\n", solved);
  EXPECT_GE(solved, 196);
}

// A pose of a seven-joint arm has a one-dimensional family of solutions: the numeric IK returns
// the one its descent from the seed reaches, so nearby seeds give nearby, different solutions,
// and a seed that already reaches the pose is the answer.
TEST(RedundantArmTest, EachSeedGetsItsOwnSolutionOfThePose) {
  const RobotModel model = RobotModel::fromMujoco(*graspsim::testing::sceneOf(scenario7()));
  const ArmIk ik(model, 1);
  std::mt19937_64 rng(5);
  int distinct = 0;
  for (int n = 0; n < 50; ++n) {
    const ArmVector q = testing::randomConfiguration(model, rng);
    const Eigen::Isometry3d X_WT = tcpPose(model, q);
    const std::optional<ArmVector> same = ik.nearestTcp(X_WT, q);
    ASSERT_TRUE(same.has_value());
    EXPECT_LT((*same - q).cwiseAbs().maxCoeff(), 1e-9);
    // Joint 3 (the upper arm's roll) turned 0.2 rad: another point of the family.
    ArmVector seed = q;
    seed[2] += 0.2;
    const std::optional<ArmVector> other = ik.nearestTcp(X_WT, seed);
    if (!other) continue;
    EXPECT_LT(poseDifference(tcpPose(model, *other), X_WT), 1e-4);
    distinct += (*other - q).cwiseAbs().maxCoeff() > 0.01;
  }
  EXPECT_GE(distinct, 45);
  // A seed of another arm's size is refused, by the numeric IK and by the analytic one.
  EXPECT_THROW(ik.solveTcp(tcpPose(model, ArmVector::Zero(7)), ArmVector::Zero(6)), std::invalid_argument);
  const RobotModel ur = RobotModel::fromMujoco(*testing::robotScene());
  EXPECT_THROW(ArmIk(ur, 1).solveTcp(tcpPose(ur, ArmVector::Zero(6)), ArmVector::Zero(7)), std::invalid_argument);
}

// A straight TCP line solved pose by pose (as planner/cartesian_path does) stays on one branch:
// no joint jumps between neighbouring poses 1 mm apart.
TEST(RedundantArmTest, FollowingALineStaysOnOneBranch) {
  const RobotModel model = RobotModel::fromMujoco(*graspsim::testing::sceneOf(scenario7()));
  const ArmIk ik(model, 1);
  const ArmVector home = Eigen::Map<const ArmVector>(scenario7().robot.home.data(), 7);
  Eigen::Isometry3d X = tcpPose(model, home);
  ArmVector q = home;
  double largest_step = 0;
  for (int k = 0; k < 200; ++k) {  // 20 cm down towards the table
    X.translation().z() -= 0.001;
    const std::optional<ArmVector> next = ik.nearestTcp(X, q);
    ASSERT_TRUE(next.has_value()) << "at " << k << " mm";
    largest_step = std::max(largest_step, (*next - q).cwiseAbs().maxCoeff());
    q = *next;
  }
  EXPECT_LT(largest_step, 0.02);
  EXPECT_LT(poseDifference(tcpPose(model, q), X), 1e-4);
}

}  // namespace
}  // namespace graspsim::planner
