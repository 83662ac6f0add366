#include "planner/motion_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <thread>

#include "planner/kinematics.h"
#include "planner/planning_scene.h"
#include "planner/robot_model.h"
#include "scenario/scenario.h"
#include "sim/checks.h"

namespace graspsim::planner {
namespace {

scenario::ObjectInstance object(const std::string& name, scenario::ShapeKind shape, double x, double y,
                           double size_a, double height) {
  scenario::ObjectInstance o;
  o.name = name;
  o.shape = shape;
  o.radius = size_a;
  o.size = Eigen::Vector3d(size_a, size_a, height);
  o.height = height;
  o.mass = 0.3;
  o.X_WO.translation() << x, y, height / 2;
  return o;
}

// The bundled scenario's robot and table with five obstacles in the workspace.
class ClutteredSceneTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new scenario::Scenario(scenario::loadScenario("scenarios/pick_cylinder.yaml"));
    scene_ = new PlanningScene(
        *scenario_,
        {object("can_a", scenario::ShapeKind::kCylinder, 0.45, 0.10, 0.035, 0.15),
         object("can_b", scenario::ShapeKind::kCylinder, 0.55, -0.15, 0.03, 0.25),
         object("box_a", scenario::ShapeKind::kBox, 0.35, -0.35, 0.12, 0.30),
         object("box_b", scenario::ShapeKind::kBox, 0.60, 0.30, 0.10, 0.40),
         object("post", scenario::ShapeKind::kCylinder, -0.30, 0.35, 0.05, 0.60)},
        0.01);
  }
  static void TearDownTestSuite() {
    delete scene_;
    delete scenario_;
  }

  static std::vector<ArmVector> validConfigurations(const CollisionChecker& checker, int n, uint64_t seed) {
    std::mt19937_64 rng(seed);
    return sampleValidConfigurations(checker, n, rng);
  }

  // Independent re-check (mj_forward on a World, not the checker's kinematics + collision):
  // steps along each segment so that the TCP moves at most 1 mm between checks.
  static std::string firstCollisionAtTcpResolution(const std::vector<ArmVector>& path) {
    sim::World world(scene_->modelPtr());
    const int tcp = scene_->model().ids().tcp_site;
    auto tcpAt = [&](const ArmVector& q) -> Eigen::Vector3d {
      world.setArmQ(q);
      world.forward();
      return Eigen::Map<const Eigen::Vector3d>(world.data()->site_xpos + 3 * tcp);
    };
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      const ArmVector& a = path[i];
      const ArmVector& b = path[i + 1];
      Eigen::Vector3d p = tcpAt(a);
      double t = 0, dt = 1e-3;
      while (t < 1.0) {
        dt = std::min(dt, 1.0 - t);
        const Eigen::Vector3d p_next = tcpAt(a + (b - a) * (t + dt));
        if ((p_next - p).norm() > 1e-3 && dt > 1e-7) {
          dt /= 2;  // too far: retry closer
          continue;
        }
        // The world is at the accepted state: check it, then try a longer step.
        t += dt;
        p = p_next;
        const std::string contact = sim::unexpectedRobotContact(world, -1);
        if (!contact.empty()) return "segment " + std::to_string(i) + ": " + contact;
        dt *= 1.5;
      }
    }
    return {};
  }

  static scenario::Scenario* scenario_;
  static PlanningScene* scene_;
};
scenario::Scenario* ClutteredSceneTest::scenario_ = nullptr;
PlanningScene* ClutteredSceneTest::scene_ = nullptr;

TEST_F(ClutteredSceneTest, SolvesRandomQueriesWithCollisionFreePaths) {
  CollisionChecker checker(*scene_);
  MotionPlanner planner(checker);
  const std::vector<ArmVector> q = validConfigurations(checker, 400, 21);
  int solved = 0;
  std::vector<double> ms;
  for (int k = 0; k < 200; ++k) {
    PlannerOptions opt;
    opt.seed = k + 1;
    opt.time_budget_s = 2.0;
    const PlanResult r = planner.plan(q[2 * k], q[2 * k + 1], opt);
    ms.push_back(r.planning_time_s * 1000);
    if (!r.ok()) {
      ADD_FAILURE() << "query " << k << ": " << planStatusName(r.status) << ": " << r.message;
      continue;
    }
    ++solved;
    ASSERT_GE(r.path.size(), 2u);
    EXPECT_EQ(r.path.front(), q[2 * k]);
    EXPECT_EQ(r.path.back(), q[2 * k + 1]);
    EXPECT_LE(r.planning_time_s, 2.2);
    const std::string collision = firstCollisionAtTcpResolution(r.path);
    EXPECT_EQ(collision, "") << "query " << k;
  }
  std::sort(ms.begin(), ms.end());
  std::printf("solved %d of 200, median %.1f ms, p95 %.1f ms\n", solved, ms[100], ms[190]);
  EXPECT_GE(solved, 198);
}

TEST_F(ClutteredSceneTest, SameSeedSamePath) {
  CollisionChecker checker(*scene_);
  MotionPlanner planner(checker);
  const std::vector<ArmVector> q = validConfigurations(checker, 2, 5);
  PlannerOptions opt;
  opt.seed = 42;
  const PlanResult a = planner.plan(q[0], q[1], opt);
  const PlanResult b = planner.plan(q[0], q[1], opt);
  ASSERT_TRUE(a.ok()) << a.message;
  EXPECT_EQ(a.path, b.path);
}

TEST_F(ClutteredSceneTest, EveryPlannerSolvesAnEasyQuery) {
  CollisionChecker checker(*scene_);
  MotionPlanner planner(checker);
  const std::vector<ArmVector> q = validConfigurations(checker, 2, 9);
  for (const char* name : {"RRTConnect", "RRTstar", "PRM", "BiTRRT", "KPIECE1"}) {
    PlannerOptions opt;
    opt.planner = name;
    opt.time_budget_s = 3.0;
    const PlanResult r = planner.plan(q[0], q[1], opt);
    EXPECT_TRUE(r.ok()) << name << ": " << r.message;
  }
  PlannerOptions bad;
  bad.planner = "AStar";
  const PlanResult r = planner.plan(q[0], q[1], bad);
  EXPECT_EQ(r.status, PlanStatus::kInvalidRequest);
  EXPECT_NE(r.message.find("RRTConnect"), std::string::npos) << r.message;
}

TEST_F(ClutteredSceneTest, StartAndGoalInCollisionAreNamed) {
  CollisionChecker checker(*scene_);
  MotionPlanner planner(checker);
  const ArmVector ok = validConfigurations(checker, 1, 3)[0];
  ArmVector into_table = ok;
  into_table << 0, -0.57, 1.5708, -1.5708, -1.5708, 0;  // wrist pushed into the table
  std::string why;
  ASSERT_FALSE(checker.isValid(into_table, &why));
  const PlanResult s = planner.plan(into_table, ok, {});
  EXPECT_EQ(s.status, PlanStatus::kStartInCollision);
  EXPECT_NE(s.message.find("'table'"), std::string::npos) << s.message;
  const PlanResult g = planner.plan(ok, into_table, {});
  EXPECT_EQ(g.status, PlanStatus::kGoalInCollision);
}

TEST_F(ClutteredSceneTest, PoseGoalsReportNoIkAndGoalsInCollision) {
  CollisionChecker checker(*scene_);
  MotionPlanner planner(checker);
  const RobotModel robot = RobotModel::fromMujoco(scene_->model());
  const ArmIk ik(robot, 1);
  const ArmVector start = validConfigurations(checker, 1, 4)[0];
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  X_WT.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix();  // pointing down

  X_WT.translation() << 2.0, 0.0, 0.3;  // beyond the arm's 0.85 m reach
  const PlanResult far = planner.planToPose(start, X_WT, ik, {});
  EXPECT_EQ(far.status, PlanStatus::kNoIk) << far.message;
  EXPECT_NE(far.message.find("no IK solution"), std::string::npos) << far.message;

  X_WT.translation() << 0.45, 0.10, 0.10;  // inside can_a (15 cm tall)
  const PlanResult inside = planner.planToPose(start, X_WT, ik, {});
  EXPECT_EQ(inside.status, PlanStatus::kGoalInCollision) << inside.message;
  EXPECT_NE(inside.message.find("'can_a'"), std::string::npos) << inside.message;

  X_WT.translation() << 0.45, 0.10, 0.35;  // above it
  const PlanResult above = planner.planToPose(start, X_WT, ik, {});
  ASSERT_TRUE(above.ok()) << above.message;
  EXPECT_EQ(above.path.front(), start);
  const Eigen::Isometry3d reached = tcpPose(robot, above.path.back());
  EXPECT_LT((reached.translation() - X_WT.translation()).norm(), 1e-6);
  EXPECT_TRUE(reached.linear().isApprox(X_WT.linear(), 1e-6));
}

TEST_F(ClutteredSceneTest, JointInterpolationIsCheckedAlongTheLine) {
  CollisionChecker checker(*scene_);
  MotionPlanner planner(checker);
  // Shoulder pan swinging the arm on an arc low over the table, through can_a at (0.45, 0.10).
  const RobotModel robot = RobotModel::fromMujoco(scene_->model());
  const double radius = std::hypot(0.45, 0.10), angle = std::atan2(0.10, 0.45);
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  X_WT.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix();  // pointing down
  X_WT.translation() << radius * std::cos(angle - 0.6), radius * std::sin(angle - 0.6), 0.12;
  const ArmVector home = Eigen::Map<const ArmVector>(scenario_->robot.home.data(), 6);
  const ArmVector a = UrIk(robot).solveTcp(X_WT, home).q[0];
  ArmVector b = a;
  b[0] += 1.2;
  ASSERT_NEAR(std::atan2(tcpPose(robot, b).translation().y(), tcpPose(robot, b).translation().x()), angle + 0.6, 1e-6);
  std::string why;
  ASSERT_TRUE(checker.isValid(a, &why)) << why;
  ASSERT_TRUE(checker.isValid(b, &why)) << why;
  const PlanResult swing = planner.interpolate(a, b);
  EXPECT_EQ(swing.status, PlanStatus::kPathInCollision);
  EXPECT_NE(swing.message.find("'can_a'"), std::string::npos) << swing.message;
  EXPECT_TRUE(swing.path.empty());

  ArmVector c = a;
  c[5] += 0.5;  // turning the wrist in place
  const PlanResult turn = planner.interpolate(a, c);
  ASSERT_TRUE(turn.ok()) << turn.message;
  EXPECT_EQ(turn.path, (std::vector<ArmVector>{a, c}));
}

// Valid only at the start and the goal themselves: nothing can connect them.
class OnlyEndpointsValid : public ValidityChecker {
 public:
  OnlyEndpointsValid(ArmVector a, ArmVector b) : a_(std::move(a)), b_(std::move(b)) {}
  bool isValid(const ArmVector& q, std::string*) const override { return q == a_ || q == b_; }

 private:
  ArmVector a_, b_;
};

TEST_F(ClutteredSceneTest, NeverValidSpaceTimesOutWithinTheBudget) {
  ArmVector a = ArmVector::Zero(6), b = ArmVector::Constant(6, 0.5);
  OnlyEndpointsValid mock(a, b);
  MotionPlanner planner(scene_->model(), mock);
  PlannerOptions opt;
  opt.time_budget_s = 0.5;
  const PlanResult r = planner.plan(a, b, opt);
  EXPECT_EQ(r.status, PlanStatus::kTimeout) << r.message;
  EXPECT_LE(r.planning_time_s, 0.55);
  EXPECT_GE(r.planning_time_s, 0.45);
}

TEST_F(ClutteredSceneTest, CollisionCheckerIsThreadSafe) {
  CollisionChecker checker(*scene_);
  const std::vector<ArmVector> q = validConfigurations(checker, 50, 77);
  std::vector<ArmVector> invalid;
  std::mt19937_64 rng(78);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  while (invalid.size() < 50) {
    ArmVector x(6);
    for (int i = 0; i < x.size(); ++i) x[i] = angle(rng);
    if (!checker.isValid(x)) invalid.push_back(x);
  }
  std::atomic<int> wrong{0};
  auto work = [&] {
    for (int rep = 0; rep < 20; ++rep) {
      for (size_t i = 0; i < q.size(); ++i) {
        wrong += !checker.isValid(q[i]);
        wrong += checker.isValid(invalid[i]);
      }
    }
  };
  std::thread t1(work), t2(work), t3(work);
  t1.join();
  t2.join();
  t3.join();
  EXPECT_EQ(wrong.load(), 0);
}

}  // namespace
}  // namespace graspsim::planner
