#include "planner/collision_checker.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "planner/kinematics.h"
#include "planner/robot_model.h"
#include "planner/ur_ik.h"
#include "scenario/scenario.h"
#include "sim/checks.h"

namespace graspsim::planner {
namespace {

scenario::ObjectInstance cylinder(const std::string& name, double x, double y, double radius, double height) {
  scenario::ObjectInstance o;
  o.name = name;
  o.shape = scenario::ShapeKind::kCylinder;
  o.radius = radius;
  o.height = height;
  o.mass = 0.3;
  o.X_WO.translation() << x, y, height / 2;
  return o;
}

class CollisionCheckerTest : public ::testing::Test {
 protected:
  CollisionCheckerTest()
      : scenario_(scenario::loadScenario("scenarios/pick_cylinder.yaml")),
        scene_(scenario_, {cylinder("can", 0.5, 0.0, 0.03, 0.12), cylinder("post", 0.45, 0.25, 0.04, 0.30)}),
        robot_(RobotModel::fromMujoco(scene_.model())),
        ik_(robot_) {}

  // An IK solution (the one nearest home) for a TCP pose, or a test failure.
  ArmVector solve(const Eigen::Isometry3d& X_WT) {
    const ArmVector home = Eigen::Map<const ArmVector>(scenario_.robot.home.data(), 6);
    const IkSolutions s = ik_.solveTcp(X_WT, home);
    EXPECT_GT(s.count, 0);
    return s.q[0];
  }

  // A side grasp of the can at its centre: approach along +x (away from the base), fingers
  // closing along y.
  Eigen::Isometry3d sideGrasp(double x, double y, double z) const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear().col(2) = Eigen::Vector3d::UnitX();   // approach
    X.linear().col(1) = Eigen::Vector3d::UnitY();   // closing
    X.linear().col(0) = Eigen::Vector3d(0, 0, -1);  // y x z
    X.translation() << x, y, z;
    return X;
  }

  scenario::Scenario scenario_;
  PlanningScene scene_;
  RobotModel robot_;
  UrIk ik_;
};

// The checker lists pairs itself; MuJoCo's full collision pass over the same model must agree
// on which configurations are valid.
TEST_F(CollisionCheckerTest, AgreesWithMujocoCollisionOnRandomConfigurations) {
  const CollisionChecker checker(scene_);
  sim::World world(scene_.modelPtr());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  int invalid = 0, disagree = 0;
  for (int k = 0; k < 5000; ++k) {
    ArmVector q(6);
    for (int i = 0; i < q.size(); ++i) q[i] = angle(rng);
    world.setArmQ(q);
    world.forward();
    const std::string contact = sim::unexpectedRobotContact(world, -1);
    std::string why;
    const bool valid = checker.isValid(q, &why);
    invalid += !valid;
    if (valid != contact.empty()) {
      ++disagree;
      ADD_FAILURE() << "q = " << q.transpose() << ": checker says " << (valid ? "valid" : why)
                    << ", mj_collision says " << (contact.empty() ? "valid" : contact);
      if (disagree > 5) break;
    }
  }
  EXPECT_EQ(disagree, 0);
  EXPECT_GT(invalid, 1000);  // the sample exercises both answers
  EXPECT_GT(checker.pairCount(), 0);
}

// The model's <exclude> pairs (wrist 1 vs wrist 3, finger vs finger) and parent-child pairs are
// not tested; non-adjacent links are.
TEST_F(CollisionCheckerTest, ListsThePairsMujocoWouldTestAndNoOthers) {
  const CollisionChecker checker(scene_);
  const mjModel* m = scene_.model().model();
  auto body = [&](const char* name) { return mj_name2id(m, mjOBJ_BODY, name); };
  auto listed = [&](int b1, int b2) {
    for (const auto& p : checker.pairs()) {
      const int a = m->geom_bodyid[p.geom1], b = m->geom_bodyid[p.geom2];
      if ((a == b1 && b == b2) || (a == b2 && b == b1)) return true;
    }
    return false;
  };
  EXPECT_FALSE(listed(body("wrist_1_link"), body("wrist_3_link")));
  EXPECT_FALSE(listed(body("finger_left"), body("finger_right")));
  EXPECT_FALSE(listed(body("forearm_link"), body("wrist_1_link")));  // parent and child
  EXPECT_TRUE(listed(body("upper_arm_link"), body("wrist_2_link")));
  EXPECT_TRUE(listed(body("finger_left"), body("base_link")) || listed(body("finger_left"), body("shoulder_link")));
  EXPECT_TRUE(listed(body("wrist_3_link"), 0));  // the table
}

// Pointing straight down over an empty part of the table, the finger tips (25 mm beyond the
// TCP) are the robot's lowest points: the clearance is the TCP height less 25 mm (and the table's
// padding), up to the shoulder link's 9 cm above the table, which no configuration changes.
TEST_F(CollisionCheckerTest, ClearanceIsTheDistanceToTheNearestObstacle) {
  const CollisionChecker checker(scene_);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (const double h : {0.04, 0.07, 0.10}) {
    X.translation() << 0.45, -0.25, h;
    EXPECT_NEAR(checker.clearance(solve(X), 0.085), h - 0.025 - PlanningScene::kTablePadding, 1e-3)
        << "TCP at " << h << " m";
  }
  X.translation() << 0.45, -0.25, 0.5;
  EXPECT_DOUBLE_EQ(checker.clearance(solve(X), 0.085), 0.085);  // nothing nearer than the cap
  EXPECT_NEAR(checker.clearance(solve(X), 0.2), 0.09 - PlanningScene::kTablePadding, 1e-3);  // the shoulder
  X.translation() << 0.45, -0.25, 0.015;                         // tips 1 cm into the table
  EXPECT_LT(checker.clearance(solve(X), 0.085), -0.004);
  // Seven values for the six-joint arm: refused, not written past the arm's qpos addresses.
  EXPECT_THROW(checker.clearance(ArmVector::Zero(7), 0.085), std::logic_error);
  EXPECT_THROW(checker.isValid(ArmVector::Zero(7)), std::logic_error);
}

TEST_F(CollisionCheckerTest, FingersTouchOnlyWhatTheyAreAllowedTo) {
  const ArmVector q_can = solve(sideGrasp(0.5, 0.03, 0.06));  // the right finger inside the can
  std::string why;
  EXPECT_FALSE(CollisionChecker(scene_).isValid(q_can, &why));
  EXPECT_NE(why.find("'can'"), std::string::npos) << why;
  EXPECT_NE(why.find("finger_"), std::string::npos) << why;

  PlanningScene touching = scene_;
  touching.allowedCollisions().allow(touching.fingerBodies(), {touching.objectBody(0)});
  const CollisionChecker allowed(touching);
  EXPECT_TRUE(allowed.isValid(q_can, &why)) << why;
  // The rule covers the can only: the same fingers in the post are still a collision.
  const ArmVector q_post = solve(sideGrasp(0.45, 0.28, 0.15));
  EXPECT_FALSE(allowed.isValid(q_post, &why));
  EXPECT_NE(why.find("'post'"), std::string::npos) << why;
  // And forbidding it again restores the check.
  touching.allowedCollisions().forbid(touching.fingerBodies(), {touching.objectBody(0)});
  EXPECT_FALSE(CollisionChecker(touching).isValid(q_can));
}

TEST_F(CollisionCheckerTest, HeldObjectMovesWithTheTcp) {
  const Eigen::Isometry3d X_W_grasp = sideGrasp(0.5, 0.0, 0.06);
  const ArmVector q_grasp = solve(X_W_grasp);
  std::string why;
  ASSERT_TRUE(CollisionChecker(scene_).isValid(q_grasp, &why)) << why;

  PlanningScene holding = scene_;
  holding.attach(0, X_W_grasp.inverse() * scene_.objectPose(0));
  // The padded can reaches 1 cm into the table where it stands: MTC's reason to allow
  // object-support contact while lifting.
  EXPECT_FALSE(CollisionChecker(holding).isValid(q_grasp, &why));
  EXPECT_EQ(why, "'can' vs 'table'");
  PlanningScene lifting = holding;
  lifting.allowedCollisions().allow(lifting.objectBody(0), lifting.tableBody());
  EXPECT_TRUE(CollisionChecker(lifting).isValid(q_grasp, &why)) << why;

  const CollisionChecker held(holding);
  Eigen::Isometry3d X_W_lifted = X_W_grasp;
  X_W_lifted.translation().z() += 0.10;
  EXPECT_TRUE(held.isValid(solve(X_W_lifted), &why)) << why;
  // Carried up to the post, the can hits it while the gripper itself stays clear. The padded
  // shapes already overlap 1 cm away; the held can collides only where the true shapes do.
  const ArmVector q_near_post = solve(sideGrasp(0.37, 0.25, 0.20));  // 1 cm between the true shapes
  EXPECT_TRUE(held.isValid(q_near_post, &why)) << why;
  const ArmVector q_at_post = solve(sideGrasp(0.39, 0.25, 0.20));    // 1 cm into the post
  EXPECT_TRUE(CollisionChecker(scene_).isValid(q_at_post, &why)) << why;
  EXPECT_FALSE(held.isValid(q_at_post, &why));
  EXPECT_EQ(why, "'can' vs 'post'");

  // Released there, the can stays where the TCP put it.
  PlanningScene released = holding;
  const Eigen::Isometry3d X_W_put = sideGrasp(0.5, -0.2, 0.06);
  released.detach(X_W_put);
  EXPECT_FALSE(released.attached().has_value());
  EXPECT_TRUE(released.objectPose(0).isApprox(X_W_put * holding.attached()->X_TO));
  EXPECT_TRUE(CollisionChecker(released).isValid(solve(sideGrasp(0.5, 0.03, 0.06)), &why)) << why;
  EXPECT_FALSE(CollisionChecker(released).isValid(solve(sideGrasp(0.5, -0.17, 0.06)), &why));
  EXPECT_NE(why.find("'can'"), std::string::npos) << why;
}

TEST_F(CollisionCheckerTest, MovedObjectsAreCheckedWhereTheyAre) {
  const ArmVector q_post = solve(sideGrasp(0.45, 0.25, 0.15));
  std::string why;
  EXPECT_FALSE(CollisionChecker(scene_).isValid(q_post, &why));
  PlanningScene moved = scene_;
  Eigen::Isometry3d X_WO = moved.objectPose(1);
  X_WO.translation().head<2>() << 0.3, -0.35;
  moved.setObjectPose(1, X_WO);
  EXPECT_TRUE(CollisionChecker(moved).isValid(q_post, &why)) << why;
  EXPECT_FALSE(CollisionChecker(moved).isValid(solve(sideGrasp(0.3, -0.35, 0.15))));
}

TEST_F(CollisionCheckerTest, GripperWidthIsPartOfTheCheckedState) {
  const ArmVector q_grasp = solve(sideGrasp(0.5, 0.0, 0.06));
  std::string why;
  ASSERT_TRUE(CollisionChecker(scene_).isValid(q_grasp, &why)) << why;
  PlanningScene closed = scene_;
  closed.setGripperWidth(0.03);  // narrower than the padded can (8 cm)
  EXPECT_FALSE(CollisionChecker(closed).isValid(q_grasp, &why));
  EXPECT_NE(why.find("'can'"), std::string::npos) << why;
}

}  // namespace
}  // namespace graspsim::planner
