// The robot stages one at a time, in a real planning scene with real IK, Cartesian paths and
// OMPL, wired into small tasks through the task core.
#include "planner/stages/robot_stages.h"

#include <gtest/gtest.h>

#include "planner/kinematics.h"
#include "planner/task/task.h"
#include "scenario/scenario.h"

namespace graspsim::planner::stages {
namespace {

scenario::ObjectInstance can(double x, double y) {
  scenario::ObjectInstance o;
  o.name = "can";
  o.shape = scenario::ShapeKind::kCylinder;
  o.radius = 0.03;
  o.height = 0.12;
  o.mass = 0.3;
  o.X_WO.translation() << x, y, 0.06;
  return o;
}

// Side grasp: approach along +x (away from the base), fingers closing along y.
Eigen::Isometry3d sideGrasp(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(2) = Eigen::Vector3d::UnitX();
  X.linear().col(1) = Eigen::Vector3d::UnitY();
  X.linear().col(0) = Eigen::Vector3d(0, 0, -1);
  X.translation() << x, y, z;
  return X;
}

class RobotStagesTest : public ::testing::Test {
 protected:
  RobotStagesTest()
      : scenario_(scenario::loadScenario("scenarios/pick_cylinder.yaml")),
        scene_(scenario_, {can(0.5, 0.0)}),
        ctx_(RobotModel::fromMujoco(scene_.model()), 0, 1),
        home_(Eigen::Map<const ArmVector>(scenario_.robot.home.data(), 6)) {}

  ArmVector solve(const Eigen::Isometry3d& X_WT) const {
    const IkSolutions s = ctx_.ik.solveTcp(X_WT, home_);
    EXPECT_GT(s.count, 0);
    return s.q[0];
  }
  const RobotState& endOf(const task::SolutionSequence& s) const { return robotState(s.end()); }

  scenario::Scenario scenario_;
  PlanningScene scene_;
  StageContext ctx_;
  ArmVector home_;
};

TEST_F(RobotStagesTest, LiftMovesTheTcpStraightUpAndCostsItsDurationAndLength) {
  task::Task t("lift");
  const ArmVector q = solve(sideGrasp(0.4, -0.2, 0.1));
  t.emplace<FixedState>("start", makeState(q, scene_));
  t.emplace<MoveRelative>("lift", ctx_, RelativeMotion{Eigen::Vector3d::UnitZ(), false, 0.1, 0.15});
  const task::TaskResult r = t.plan();
  ASSERT_EQ(r.status, task::TaskStatus::kSuccess) << t.report().toText();
  const task::SubTrajectory& lift = r.solutions[0].steps.back();
  const Eigen::Vector3d rise = tcpPose(ctx_.robot, endOf(r.solutions[0]).q).translation() -
                               tcpPose(ctx_.robot, q).translation();
  EXPECT_NEAR(rise.z(), 0.15, 1e-6);
  EXPECT_NEAR(rise.head<2>().norm(), 0.0, 1e-6);
  const auto& segment = std::any_cast<const Segment&>(lift.trajectory);
  EXPECT_EQ(segment.kind, Segment::Kind::kArm);
  EXPECT_EQ(segment.path.front(), q);
  double length = 0;
  for (std::size_t i = 0; i + 1 < segment.path.size(); ++i) length += (segment.path[i + 1] - segment.path[i]).norm();
  EXPECT_NEAR(lift.cost, segment.trajectory.duration() + kPathLengthCost * length, 1e-9);
}

TEST_F(RobotStagesTest, AMotionShortOfItsMinimumFailsSayingHowFarItGot) {
  task::Task t("down");
  t.emplace<FixedState>("start", makeState(solve(sideGrasp(0.4, -0.2, 0.1)), scene_));
  // Straight down into the table: the fingers meet it after a few centimetres.
  t.emplace<MoveRelative>("down", ctx_, RelativeMotion{-Eigen::Vector3d::UnitZ(), false, 0.1, 0.1});
  const task::TaskResult r = t.plan();
  EXPECT_EQ(r.status, task::TaskStatus::kFailed);
  const task::StageReport report = t.report();
  ASSERT_FALSE(report.children[1].comments.empty());
  const std::string& why = report.children[1].comments[0];
  EXPECT_NE(why.find("down: moved "), std::string::npos) << why;
  EXPECT_NE(why.find("of at least 100 mm"), std::string::npos) << why;
  EXPECT_NE(why.find("'table'"), std::string::npos) << why;
}

TEST_F(RobotStagesTest, ApproachIsComputedBackwardFromTheGraspIk) {
  task::Task t("grasp");
  t.emplace<FixedState>("current", makeState(home_, scene_));
  t.emplace<Connect>("connect", ctx_, PlannerOptions{});
  auto& grasp = t.emplace<task::SerialContainer>("grasp");
  grasp.emplace<MoveRelativeBackward>("approach", ctx_, RelativeMotion{Eigen::Vector3d::UnitZ(), true, 0.10, 0.12});
  const Eigen::Isometry3d X_grasp = sideGrasp(0.5, 0.0, 0.07);
  grasp.emplace<GraspIk>("grasp IK", ctx_, scene_, home_, std::vector<GraspOption>{{X_grasp, 0.8, 0.06}}, 2);
  const task::TaskResult r = t.plan(1);
  ASSERT_EQ(r.status, task::TaskStatus::kSuccess) << t.report().toText();
  const task::SolutionSequence& s = r.solutions[0];
  ASSERT_EQ(s.steps.size(), 4u);  // current, connect, approach, grasp IK
  const auto& approach = std::any_cast<const Segment&>(s.steps[2].trajectory);
  // The approach ends at the grasp and starts 10 to 12 cm back on the approach axis.
  const Eigen::Isometry3d X_start = tcpPose(ctx_.robot, approach.path.front());
  const Eigen::Isometry3d X_end = tcpPose(ctx_.robot, approach.path.back());
  EXPECT_LT((X_end.translation() - X_grasp.translation()).norm(), 1e-6);
  const Eigen::Vector3d back = X_grasp.translation() - X_start.translation();
  EXPECT_GE(back.x(), 0.10 - 1e-9);
  EXPECT_LE(back.x(), 0.12 + 1e-9);
  EXPECT_LT(back.tail<2>().norm(), 1e-6);
  // The connect ends where the approach starts; the whole starts at home.
  const auto& transit = std::any_cast<const Segment&>(s.steps[1].trajectory);
  EXPECT_EQ(transit.path.front(), home_);
  EXPECT_EQ(transit.path.back(), approach.path.front());
  EXPECT_NEAR(s.steps[3].cost, kGraspScoreCost * (1 - 0.8), 1e-12);
}

TEST_F(RobotStagesTest, UnreachableGraspIsAFailureNamingIt) {
  task::Task t("grasp");
  t.emplace<GraspIk>("grasp IK", ctx_, scene_, home_,
                     std::vector<GraspOption>{{sideGrasp(1.5, 0.0, 0.07), 0.9, 0.06}, {sideGrasp(0.5, 0.0, 0.07), 0.5, 0.06}}, 1);
  const task::TaskResult r = t.plan();
  ASSERT_EQ(r.solutions.size(), 1u);  // the second grasp
  const task::StageReport report = t.report();
  ASSERT_FALSE(report.children[0].comments.empty());
  EXPECT_NE(report.children[0].comments[0].find("grasp IK: no IK solution for grasp 1 of 2: no IK solution: out of reach"),
            std::string::npos)
      << report.children[0].comments[0];
}

TEST_F(RobotStagesTest, AttachKeepsTheObjectWhereItIsAndConnectOnlyJoinsTheSameHold) {
  const Eigen::Isometry3d X_grasp = sideGrasp(0.5, 0.0, 0.06);
  const ArmVector q = solve(X_grasp);
  task::Task t("attach");
  t.emplace<FixedState>("start", makeState(q, scene_));
  t.emplace<ModifyPlanningScene>("attach", ctx_, std::vector<SceneChange>{{SceneChange::Kind::kAttach, 0, {}, {}, "attach target"}});
  const task::TaskResult r = t.plan();
  ASSERT_EQ(r.status, task::TaskStatus::kSuccess);
  const PlanningScene& held = endOf(r.solutions[0]).scene;
  ASSERT_TRUE(held.attached().has_value());
  EXPECT_TRUE((X_grasp * held.attached()->X_TO).isApprox(scene_.objectPose(0), 1e-9));

  // A Connect between a state holding the can this way and one holding it 2 cm further up the
  // fingers (the TCP's x points down) is not attempted.
  class Probe : public Connect {
   public:
    using Connect::Connect;
    bool compatibleFor(const task::InterfaceState& a, const task::InterfaceState& b) const { return compatible(a, b); }
  };
  Probe probe("transport", ctx_, PlannerOptions{});
  PlanningScene other = scene_;
  Eigen::Isometry3d lower = held.attached()->X_TO;
  lower.translation().x() -= 0.02;
  other.attach(0, lower);
  const task::InterfaceState a = makeState(q, held), b = makeState(q, held), c = makeState(q, other);
  EXPECT_TRUE(probe.compatibleFor(a, b));
  EXPECT_FALSE(probe.compatibleFor(a, c));
  EXPECT_FALSE(probe.compatibleFor(a, makeState(q, scene_)));  // holding against empty-handed

  // The pick's hold (FK of the grasp IK, then attach) matches PlaceIk's hold of the same grasp
  // (from the grasp pose), and not that of another grasp.
  const std::vector<GraspOption> grasps{{X_grasp, 0.8, 0.06}, {sideGrasp(0.5, 0.0, 0.08), 0.7, 0.06}};
  task::Task pick("pick");
  pick.emplace<GraspIk>("grasp IK", ctx_, scene_, home_, std::vector<GraspOption>{grasps[0]}, 1);
  pick.emplace<ModifyPlanningScene>("attach", ctx_, std::vector<SceneChange>{{SceneChange::Kind::kAttach, 0, {}, {}, "attach target"}});
  const task::TaskResult picked = pick.plan();
  ASSERT_EQ(picked.solutions.size(), 1u) << pick.report().toText();
  Eigen::Isometry3d X_place = scene_.objectPose(0);
  X_place.translation().y() -= 0.2;
  task::Task place("place");
  place.emplace<PlaceIk>("place IK", ctx_, scene_, home_, grasps, std::vector<Eigen::Isometry3d>{X_place}, 1);
  const task::TaskResult placed = place.plan();
  ASSERT_EQ(placed.solutions.size(), 2u) << place.report().toText();
  const task::InterfaceState& lifted = picked.solutions[0].end();
  // Solutions are ranked by cost (0 for both): generation order, grasp 1 first.
  EXPECT_TRUE(probe.compatibleFor(lifted, placed.solutions[0].end()));
  EXPECT_FALSE(probe.compatibleFor(lifted, placed.solutions[1].end()));
}

}  // namespace
}  // namespace graspsim::planner::stages
