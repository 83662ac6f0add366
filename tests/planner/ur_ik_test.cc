#include "planner/ur_ik.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "planner/arm_ik.h"
#include "planner/kinematics.h"
#include "planner_test_util.h"
#include "support/fixture_robots.h"

namespace graspsim::planner {
namespace {

using testing::rotationDistance;

// Largest joint difference modulo 2*pi, rad.
double angularDistance(const ArmVector& a, const ArmVector& b) {
  double worst = 0;
  for (int i = 0; i < 6; ++i) {
    worst = std::max(worst, std::abs(std::remainder(a[i] - b[i], 2 * std::numbers::pi)));
  }
  return worst;
}

class UrIkTest : public ::testing::Test {
 protected:
  UrIkTest() : model_(RobotModel::fromMujoco(*testing::robotScene())), ik_(model_) {}

  // Every solution reproduces X_WT; returns the distance of the nearest to q_true.
  double checkSolutions(const IkSolutions& solutions, const Eigen::Isometry3d& X_WT,
                        const ArmVector& q_true, const RobotModel* of = nullptr) {
    const RobotModel& model = of != nullptr ? *of : model_;
    double nearest = INFINITY;
    for (int k = 0; k < solutions.count; ++k) {
      const ArmVector& q = solutions.q[k];
      EXPECT_FALSE(q.hasNaN());
      EXPECT_TRUE(model.withinLimits(q)) << q.transpose();
      const Eigen::Isometry3d X = tcpPose(model, q);
      EXPECT_LT((X.translation() - X_WT.translation()).norm(), 1e-6) << q.transpose();
      EXPECT_LT(rotationDistance(X.linear(), X_WT.linear()), 1e-6) << q.transpose();
      nearest = std::min(nearest, angularDistance(q, q_true));
    }
    return nearest;
  }

  RobotModel model_;
  UrIk ik_;
  std::mt19937_64 rng_{3};
};

TEST_F(UrIkTest, ReadsTheUr5eDhParameters) {
  EXPECT_NEAR(ik_.dh().d1, 0.1625, 1e-12);
  EXPECT_NEAR(ik_.dh().a2, -0.425, 1e-12);
  EXPECT_NEAR(ik_.dh().a3, -0.3922, 1e-12);
  EXPECT_NEAR(ik_.dh().d4, 0.1333, 1e-12);
  EXPECT_NEAR(ik_.dh().d5, 0.0997, 1e-12);
  EXPECT_NEAR(ik_.dh().d6, 0.0996, 1e-12);
  const UrIk from_urdf(RobotModel::fromUrdf(testing::urdfPath(), "base_link", "tcp"));
  EXPECT_NEAR(from_urdf.dh().a3, -0.3922, 1e-12);
}

TEST_F(UrIkTest, FindsTheGeneratingConfigurationAmongReproducingSolutions) {
  int total = 0, found = 0;
  for (int n = 0; n < 1000; ++n) {
    const ArmVector q_true = testing::randomConfiguration(model_, rng_);
    const ArmVector seed = testing::randomConfiguration(model_, rng_);
    const Eigen::Isometry3d X_WT = tcpPose(model_, q_true);
    const IkSolutions solutions = ik_.solveTcp(X_WT, seed);
    total += solutions.count;
    const double nearest = checkSolutions(solutions, X_WT, q_true);
    EXPECT_LT(nearest, 1e-6) << "q = " << q_true.transpose();
    found += nearest < 1e-6;
    for (int k = 1; k < solutions.count; ++k) {
      EXPECT_LE((solutions.q[k - 1] - seed).norm(), (solutions.q[k] - seed).norm());
    }
  }
  std::printf(
      "UR IK over 1000 poses: generating configuration found %d times, %.2f solutions/pose\n",
      found, total / 1000.0);
}

TEST_F(UrIkTest, SeedAtTheAnswerReturnsItFirst) {
  const ArmVector q_true = (ArmVector(6) << 5.5, -1.2, 1.9, -2.0, -1.4, -4.0).finished();
  const IkSolutions solutions = ik_.solveTcp(tcpPose(model_, q_true), q_true);
  ASSERT_GT(solutions.count, 0);
  EXPECT_LT((solutions.q[0] - q_true).cwiseAbs().maxCoeff(), 1e-9);
}

TEST_F(UrIkTest, FlangeAndTcpTargetsAgree) {
  const ArmVector q_true = testing::randomConfiguration(model_, rng_);
  const IkSolutions a = ik_.solveTcp(tcpPose(model_, q_true), q_true);
  const IkSolutions b = ik_.solveFlange(flangePose(model_, q_true), q_true);
  ASSERT_EQ(a.count, b.count);
  for (int k = 0; k < a.count; ++k) EXPECT_LT((a.q[k] - b.q[k]).norm(), 1e-9);
}

TEST_F(UrIkTest, WristSingularPosesGiveReproducingSolutions) {
  for (const double q5 : {0.0, std::numbers::pi, -std::numbers::pi, 1e-9}) {
    for (int n = 0; n < 100; ++n) {
      ArmVector q_true = testing::randomConfiguration(model_, rng_);
      q_true[4] = q5;
      const Eigen::Isometry3d X_WT = tcpPose(model_, q_true);
      const IkSolutions solutions = ik_.solveTcp(X_WT, q_true);
      EXPECT_GT(solutions.count, 0) << q_true.transpose();
      checkSolutions(solutions, X_WT, q_true);
    }
  }
}

// a2 c2 + a3 c23 + d5 s234 = 0: the wrist point is on the shoulder axis' cylinder of radius d4.
TEST_F(UrIkTest, ShoulderSingularPosesGiveReproducingSolutions) {
  const UrDhParameters& dh = ik_.dh();
  int found = 0;
  for (int n = 0; n < 100; ++n) {
    ArmVector q_true = testing::randomConfiguration(model_, rng_);
    const double A = dh.a2 + dh.a3 * std::cos(q_true[2]) + dh.d5 * std::sin(q_true[2] + q_true[3]);
    const double B = -dh.a3 * std::sin(q_true[2]) + dh.d5 * std::cos(q_true[2] + q_true[3]);
    q_true[1] = std::atan2(-A, B);
    const Eigen::Isometry3d X_WT = tcpPose(model_, q_true);
    const IkSolutions solutions = ik_.solveTcp(X_WT, q_true);
    EXPECT_GT(solutions.count, 0) << q_true.transpose();
    found += checkSolutions(solutions, X_WT, q_true) < 1e-6;
  }
  std::printf("shoulder-singular poses: generating configuration found in %d of 100\n", found);
}

TEST_F(UrIkTest, OutOfReachGivesNoSolutions) {
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  X_WT.translation() << 2.0, 0.0, 0.5;
  EXPECT_EQ(ik_.solveTcp(X_WT, ArmVector::Zero(6)).count, 0);
}

TEST_F(UrIkTest, NarrowLimitsFilterSolutions) {
  RobotModel narrow = model_;
  narrow.lower_limits[2] = 0;  // elbow up only
  const UrIk ik(narrow);
  const ArmVector q_true = (ArmVector(6) << 0.3, -1.2, 1.5, -1.9, -1.6, 0.4).finished();
  const IkSolutions solutions = ik.solveTcp(tcpPose(narrow, q_true), q_true);
  ASSERT_GT(solutions.count, 0);
  for (int k = 0; k < solutions.count; ++k) EXPECT_GE(solutions.q[k][2], 0);
  EXPECT_LT((solutions.q[0] - q_true).norm(), 1e-9);
}

TEST_F(UrIkTest, RejectsAChainThatIsNotUrType) {
  RobotModel bent = model_;
  bent.joints[2].axis_J = Eigen::Vector3d::UnitX();
  try {
    const UrIk ik(bent);
    FAIL() << "expected UrIkError";
  } catch (const UrIkError& e) {
    EXPECT_NE(std::string(e.what()).find("'elbow_joint'"), std::string::npos) << e.what();
  }
}


// The same UR5e written with URDF-style frames (joints about local y, rotated link frames, one
// axis flipped in its frame, a joint off its body's origin), as MJCF and as URDF (converted on
// load): the same kinematics, so the same DH parameters and the same solutions.
TEST_F(UrIkTest, AUr5eInUrdfStyleFramesGivesTheBundledSolutions) {
  static const scenario::Scenario urdf =
      scenario::loadScenario(graspsim::testing::scenarioPath("pick_cylinder_ur5e_urdf.yaml"));
  for (const scenario::Scenario* s : {&graspsim::testing::yframesScenario(), &urdf}) {
  SCOPED_TRACE(s->name);
  const auto scene = graspsim::testing::sceneOf(*s);
  const RobotModel yframes = RobotModel::fromMujoco(*scene);
  const UrIk ik(yframes);
  EXPECT_NEAR(ik.dh().d1, 0.1625, 1e-9);
  EXPECT_NEAR(std::abs(ik.dh().a2), 0.425, 1e-9);
  EXPECT_NEAR(std::abs(ik.dh().a3), 0.3922, 1e-9);
  EXPECT_NEAR(std::abs(ik.dh().d4), 0.1333, 1e-9);
  EXPECT_NEAR(std::abs(ik.dh().d5), 0.0997, 1e-9);
  int compared = 0;
  for (int n = 0; n < 200; ++n) {
    const ArmVector q = testing::randomConfiguration(model_, rng_);
    const Eigen::Isometry3d X_WT = tcpPose(model_, q);
    ASSERT_LT((tcpPose(yframes, q).translation() - X_WT.translation()).norm(), 1e-9);
    const IkSolutions a = ik_.solveTcp(X_WT, q), b = ik.solveTcp(X_WT, q);
    ASSERT_EQ(a.count, b.count) << q.transpose();
    // Equal up to 2*pi: a joint exactly pi from the seed (the wrist flip's q6) may wrap either way.
    for (int k = 0; k < a.count; ++k) {
      double nearest = INFINITY;
      for (int l = 0; l < b.count; ++l) nearest = std::min(nearest, angularDistance(a.q[k], b.q[l]));
      EXPECT_LT(nearest, 1e-7) << k;
    }
    compared += a.count;
  }
  EXPECT_GT(compared, 200 * 4);
  }
}

// A joint axis that points the other way reverses that joint's angle; the chain stays UR-type
// and every solution reproduces the pose.
TEST_F(UrIkTest, AFlippedAxisStaysAnalytic) {
  RobotModel flipped = model_;
  flipped.joints[2].axis_J = -flipped.joints[2].axis_J;
  flipped.joints[4].axis_J = -flipped.joints[4].axis_J;
  const UrIk ik(flipped);
  for (int n = 0; n < 100; ++n) {
    const ArmVector q = testing::randomConfiguration(flipped, rng_);
    const Eigen::Isometry3d X_WT = tcpPose(flipped, q);
    const IkSolutions solutions = ik.solveTcp(X_WT, q);
    ASSERT_GT(solutions.count, 0) << q.transpose();
    EXPECT_LT(checkSolutions(solutions, X_WT, q, &flipped), 1e-6);
  }
}

// A 6R arm with a spherical wrist is not UR-type: ArmIk says why and solves numerically, from
// the seed and from fixed restarts, so the answer does not depend on earlier queries.
TEST(ArmIkTest, NumericForANonUrArmReachesRandomPosesDeterministically) {
  const auto scene = graspsim::testing::sceneOf(graspsim::testing::generic6rScenario());
  const RobotModel model = RobotModel::fromMujoco(*scene);
  EXPECT_THROW(UrIk{model}, UrIkError);
  const ArmIk ik(model, 1);
  EXPECT_FALSE(ik.analytic());
  EXPECT_NE(ik.numericReason().find("joint_4"), std::string::npos) << ik.numericReason();
  std::mt19937_64 rng(11);
  int solved = 0, several = 0;
  for (int n = 0; n < 200; ++n) {
    const ArmVector q_true = testing::randomConfiguration(model, rng);
    const ArmVector seed = testing::randomConfiguration(model, rng);
    const Eigen::Isometry3d X_WT = tcpPose(model, q_true);
    const IkSolutions solutions = testing::solveAndCheck(ik, model, X_WT, seed, n < 10);
    solved += solutions.count > 0;
    several += solutions.count > 1;
    // From a seed near the answer, the nearest solution is the answer's branch (path following):
    // within the tolerances' slack, which near a wrist singularity is some mrad, not the
    // 0.5-3 rad between branches.
    const std::optional<ArmVector> near = ik.nearestTcp(X_WT, q_true + ArmVector::Constant(6, 0.01));
    ASSERT_TRUE(near.has_value());
    EXPECT_LT((*near - q_true).cwiseAbs().maxCoeff(), 0.02);
  }
  std::printf("numeric IK on generic6r: %d of 200 random poses solved, %d with several solutions\n", solved, several);
  EXPECT_GE(solved, 196);
  EXPECT_GE(several, 100);
}

}  // namespace
}  // namespace graspsim::planner
