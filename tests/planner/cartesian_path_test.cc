#include "planner/cartesian_path.h"

#include <gtest/gtest.h>

#include "planner/collision_checker.h"
#include "planner/kinematics.h"
#include "scenario/scenario.h"
#include "sim/scene.h"

namespace graspsim::planner {
namespace {

// A pre-grasp-like configuration over the table of the bundled scenario.
const ArmVector kOverTable = (ArmVector(6) << 0.3, -1.2, 1.5, -1.9, -1.6, 0.4).finished();

std::shared_ptr<const sim::Scene> bundledScene() {
  static const scenario::Scenario scenario = scenario::loadScenario("scenarios/pick_cylinder.yaml");
  return sim::Scene::compile(scenario::sample(scenario, 1));
}

Eigen::Isometry3d translated(const Eigen::Isometry3d& X, const Eigen::Vector3d& d) {
  Eigen::Isometry3d out = X;
  out.translation() += d;
  return out;
}

// Largest joint change between consecutive waypoints, rad.
double largestJointStep(const std::vector<ArmVector>& path) {
  double worst = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    worst = std::max(worst, (path[i] - path[i - 1]).cwiseAbs().maxCoeff());
  }
  return worst;
}

// Rejects configurations whose TCP is in a 1 mm horizontal band, thinner than a path step, so
// only the motion between two waypoints can meet it.
class BandChecker : public ValidityChecker {
 public:
  BandChecker(const RobotModel& model, double z) : model_(model), z_(z) {}
  bool isValid(const ArmVector& q, std::string* why) const override {
    if (std::abs(tcpPose(model_, q).translation().z() - z_) > 5e-4) return true;
    if (why != nullptr) *why = "'tcp' vs 'band'";
    return false;
  }

 private:
  const RobotModel& model_;
  double z_;
};

class CartesianPathTest : public ::testing::Test {
 protected:
  CartesianPathTest()
      : scene_(bundledScene()), model_(RobotModel::fromMujoco(*scene_)), planner_(model_) {}

  std::shared_ptr<const sim::Scene> scene_;
  RobotModel model_;
  CartesianPlanner planner_;
};

TEST_F(CartesianPathTest, VerticalLiftIsStraightWithinAMillimetre) {
  const Eigen::Isometry3d X_WT_start = tcpPose(model_, kOverTable);
  const Eigen::Vector3d lift(0, 0, 0.15);
  const CartesianPathResult r = planner_.plan(kOverTable, translated(X_WT_start, lift));
  ASSERT_TRUE(r.complete()) << r.comment;
  EXPECT_EQ(r.fraction, 1.0);
  EXPECT_EQ(r.path.size(), 16u);  // 15 steps of 1 cm
  // The TCP along the joint-space polyline, 50 samples per step, against the ideal line.
  const Eigen::Vector3d p_a = X_WT_start.translation(), u = lift.normalized();
  double worst = 0;
  for (size_t i = 1; i < r.path.size(); ++i) {
    for (int k = 0; k <= 50; ++k) {
      const ArmVector q = r.path[i - 1] + (r.path[i] - r.path[i - 1]) * (k / 50.0);
      const Eigen::Vector3d d = tcpPose(model_, q).translation() - p_a;
      worst = std::max(worst, (d - d.dot(u) * u).norm());
    }
  }
  EXPECT_LE(worst, 1e-3);
  std::printf("15 cm lift: %zu waypoints, largest distance from the line %.3f mm\n",
              r.path.size(), worst * 1e3);
  for (const ArmVector& q : r.path) {
    EXPECT_LT(Eigen::AngleAxisd(tcpPose(model_, q).linear().transpose() * X_WT_start.linear()).angle(),
              1e-6);
  }
  const Eigen::Isometry3d X_WT_end = tcpPose(model_, r.path.back());
  EXPECT_NEAR((X_WT_end.translation() - p_a - lift).norm(), 0.0, 1e-6);
}

TEST_F(CartesianPathTest, InvalidMotionBetweenWaypointsStopsThePath) {
  const Eigen::Isometry3d X_WT_start = tcpPose(model_, kOverTable);
  const BandChecker band(model_, X_WT_start.translation().z() + 0.0755);  // between 7 and 8 cm
  CartesianPathOptions options;
  options.checker = &band;
  options.motion_resolution = 1e-3;
  const CartesianPathResult r =
      planner_.plan(kOverTable, translated(X_WT_start, Eigen::Vector3d(0, 0, 0.15)), options);
  EXPECT_EQ(r.status, CartesianStatus::kMotionInvalid) << r.comment;
  EXPECT_EQ(r.path.size(), 8u);  // the start and 7 steps
  EXPECT_NEAR(r.fraction, 7.0 / 15.0, 1e-12);
  EXPECT_EQ(r.comment, "motion in collision at 53% of the path: 'tcp' vs 'band'");
}

TEST_F(CartesianPathTest, StretchingBeyondReachStopsShortWithoutJumping) {
  const Eigen::Isometry3d X_WT_start = tcpPose(model_, kOverTable);
  Eigen::Vector3d outward = X_WT_start.translation() - model_.X_WB.translation();
  outward.z() = 0;
  const CartesianPathResult r =
      planner_.plan(kOverTable, translated(X_WT_start, 1.0 * outward.normalized()));
  EXPECT_FALSE(r.complete());
  EXPECT_GT(r.fraction, 0.0);
  EXPECT_LT(r.fraction, 1.0);
  EXPECT_LE(largestJointStep(r.path), CartesianPathOptions().max_joint_step);
  std::printf("stretch: %s, fraction %.2f: %s\n", cartesianStatusName(r.status), r.fraction,
              r.comment.c_str());
}

TEST_F(CartesianPathTest, ThroughTheWristSingularityStopsShortWithoutJumping) {
  // Across q5 = 0: the nearest IK branch turns joints 4 and 6 by about pi near the singularity.
  ArmVector q_a = kOverTable, q_b = kOverTable;
  q_a[4] = 0.1;
  q_b[4] = -0.1;
  const CartesianPathResult r = planner_.plan(q_a, tcpPose(model_, q_b));
  EXPECT_FALSE(r.complete());
  EXPECT_LT(r.fraction, 1.0);
  EXPECT_LE(largestJointStep(r.path), CartesianPathOptions().max_joint_step);
  EXPECT_TRUE(r.status == CartesianStatus::kJump || r.status == CartesianStatus::kNoIkSolution)
      << cartesianStatusName(r.status);
  std::printf("wrist: %s, fraction %.2f: %s\n", cartesianStatusName(r.status), r.fraction,
              r.comment.c_str());
}

TEST_F(CartesianPathTest, WaypointInCollisionStopsThePathNamingTheGeoms) {
  const scenario::SceneInstance& truth = scene_->instance();
  const CollisionChecker checker(PlanningScene(*truth.scenario, truth.objects, 0.0));
  CartesianPathOptions options;
  options.checker = &checker;
  const Eigen::Isometry3d X_WT_start = tcpPose(model_, kOverTable);
  ASSERT_TRUE(checker.isValid(kOverTable));
  const Eigen::Vector3d down(0, 0, -X_WT_start.translation().z() - 0.05);  // 5 cm into the table
  const CartesianPathResult r = planner_.plan(kOverTable, translated(X_WT_start, down), options);
  EXPECT_EQ(r.status, CartesianStatus::kWaypointInvalid) << r.comment;
  EXPECT_NE(r.comment.find("waypoint in collision"), std::string::npos) << r.comment;
  EXPECT_NE(r.comment.find("'table'"), std::string::npos) << r.comment;
  EXPECT_GT(r.fraction, 0.0);
  EXPECT_LT(r.fraction, 1.0);
  for (const ArmVector& q : r.path) EXPECT_TRUE(checker.isValid(q));
  std::printf("down into the table: fraction %.2f: %s\n", r.fraction, r.comment.c_str());
}

TEST_F(CartesianPathTest, ZeroLengthPathAndBadOptions) {
  CartesianPathOptions options;
  options.max_step = 0;
  EXPECT_EQ(planner_.plan(kOverTable, tcpPose(model_, kOverTable), options).status,
            CartesianStatus::kInvalidRequest);
  // A zero-length path is one IK step onto the start.
  const CartesianPathResult r = planner_.plan(kOverTable, tcpPose(model_, kOverTable));
  EXPECT_TRUE(r.complete());
  EXPECT_LT((r.path.back() - kOverTable).norm(), 1e-6);
}

}  // namespace
}  // namespace graspsim::planner
