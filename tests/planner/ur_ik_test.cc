#include "planner/ur_ik.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/kinematics.h"
#include "planner_test_util.h"

namespace graspsim::planner {
namespace {

using testing::rotationDistance;

// Largest joint difference modulo 2*pi, rad.
double angularDistance(const ArmVector& a, const ArmVector& b) {
  double worst = 0;
  for (int i = 0; i < kArmDof; ++i) {
    worst = std::max(worst, std::abs(std::remainder(a[i] - b[i], 2 * M_PI)));
  }
  return worst;
}

class UrIkTest : public ::testing::Test {
 protected:
  UrIkTest() : model_(RobotModel::fromMujoco(*testing::robotScene())), ik_(model_) {}

  // Every solution reproduces X_WT; returns the distance of the nearest to q_true.
  double checkSolutions(const IkSolutions& solutions, const Eigen::Isometry3d& X_WT,
                        const ArmVector& q_true) {
    double nearest = INFINITY;
    for (int k = 0; k < solutions.count; ++k) {
      const ArmVector& q = solutions.q[k];
      EXPECT_FALSE(q.hasNaN());
      EXPECT_TRUE(model_.withinLimits(q)) << q.transpose();
      const Eigen::Isometry3d X = tcpPose(model_, q);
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
  const ArmVector q_true = (ArmVector() << 5.5, -1.2, 1.9, -2.0, -1.4, -4.0).finished();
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
  for (const double q5 : {0.0, M_PI, -M_PI, 1e-9}) {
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
  EXPECT_EQ(ik_.solveTcp(X_WT, ArmVector::Zero()).count, 0);
}

TEST_F(UrIkTest, NarrowLimitsFilterSolutions) {
  RobotModel narrow = model_;
  narrow.lower_limits[2] = 0;  // elbow up only
  const UrIk ik(narrow);
  const ArmVector q_true = (ArmVector() << 0.3, -1.2, 1.5, -1.9, -1.6, 0.4).finished();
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

}  // namespace
}  // namespace graspsim::planner
