#include "planner/time_parameterization.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "planner/cartesian_path.h"
#include "planner/kinematics.h"
#include "scenario/scenario.h"
#include "sim/scene.h"

namespace graspsim::planner {
namespace {

const ArmVector kOverTable = (ArmVector(6) << 0.3, -1.2, 1.5, -1.9, -1.6, 0.4).finished();
constexpr double kTolerance = 1.02;  // the cubic Hermite interpolation between knots

const RobotModel& bundledRobot() {
  static const scenario::Scenario scenario = scenario::loadScenario("scenarios/pick_cylinder.yaml");
  static const RobotModel model = RobotModel::fromMujoco(*sim::Scene::compile(scenario::sample(scenario, 1)));
  return model;
}

// The IK waypoints of a 15 cm vertical lift from kOverTable.
std::vector<ArmVector> liftPath() {
  Eigen::Isometry3d X_WT = tcpPose(bundledRobot(), kOverTable);
  X_WT.translation().z() += 0.15;
  const CartesianPathResult r = CartesianPlanner(bundledRobot()).plan(kOverTable, X_WT);
  EXPECT_TRUE(r.complete()) << r.comment;
  return r.path;
}

// Sharp corners, long segments and a duplicate: what an OMPL path looks like.
std::vector<ArmVector> cornerPath() {
  const ArmVector turn = (ArmVector(6) << 1.2, 0, 0, 0, 0, 0).finished();
  const ArmVector up = (ArmVector(6) << 0, -0.8, 0.6, 0, 0.5, -1.0).finished();
  return {kOverTable, kOverTable + turn, kOverTable + turn, kOverTable + turn + up,
          kOverTable + up, kOverTable + up + 0.01 * turn};
}

// Sampled at 1 ms: within the limits, at rest at both ends, every waypoint at a knot.
void expectValid(const sim::JointTrajectory& traj, const std::vector<ArmVector>& waypoints) {
  const RobotModel& model = bundledRobot();
  ASSERT_FALSE(traj.empty());
  double worst_v = 0, worst_a = 0;  // of the limit
  for (double t = 0; t <= traj.duration() + 1e-9; t += 1e-3) {
    const sim::JointSample s = traj.sample(t);
    worst_v = std::max(worst_v, (s.qd.cwiseAbs().array() / model.velocity_limits.array()).maxCoeff());
    worst_a = std::max(worst_a, (s.qdd.cwiseAbs().array() / model.acceleration_limits.array()).maxCoeff());
  }
  EXPECT_LE(worst_v, kTolerance);
  EXPECT_LE(worst_a, kTolerance);
  EXPECT_EQ(traj.points().front().qd, ArmVector::Zero(6));
  EXPECT_EQ(traj.points().back().qd, ArmVector::Zero(6));
  EXPECT_EQ(traj.points().front().q, waypoints.front());
  EXPECT_EQ(traj.points().back().q, waypoints.back());
  size_t next = 0;  // waypoints in order along the knots
  for (const sim::TrajectoryPoint& p : traj.points()) {
    while (next < waypoints.size() && (p.q - waypoints[next]).cwiseAbs().maxCoeff() <= 1e-9) ++next;
  }
  EXPECT_EQ(next, waypoints.size()) << "waypoint " << next << " is at no knot";
  double largest_dt = 0;
  for (size_t i = 1; i < traj.points().size(); ++i) {
    largest_dt = std::max(largest_dt, traj.points()[i].t - traj.points()[i - 1].t);
  }
  EXPECT_LE(largest_dt, TimeParameterizationOptions().knot_dt + 1e-12);
  std::printf("%zu waypoints: %.3f s, %zu knots, peak |qd| %.3f and |qdd| %.3f of the limits\n",
              waypoints.size(), traj.duration(), traj.points().size(), worst_v, worst_a);
}

TEST(TimeParameterizationTest, CartesianLiftWithinLimitsThroughEveryWaypoint) {
  const std::vector<ArmVector> path = liftPath();
  const sim::JointTrajectory traj = timeParameterize(path, bundledRobot());
  expectValid(traj, path);
  // Kept at speed through the gentle turns: much faster than stopping at every waypoint.
  TimeParameterizationOptions stop_everywhere;
  stop_everywhere.max_blend_angle = 0;
  const double stopping = timeParameterize(path, bundledRobot(), stop_everywhere).duration();
  EXPECT_LT(traj.duration(), 0.5 * stopping);
  std::printf("lift: %.3f s blended, %.3f s stopping at every waypoint\n", traj.duration(), stopping);
}

TEST(TimeParameterizationTest, CartesianLiftTrajectoryKeepsTheTcpOnTheLine) {
  const std::vector<ArmVector> path = liftPath();
  const sim::JointTrajectory traj = timeParameterize(path, bundledRobot());
  const Eigen::Vector3d p_a = tcpPose(bundledRobot(), path.front()).translation();
  double worst = 0;
  for (double t = 0; t <= traj.duration() + 1e-9; t += 1e-3) {
    const Eigen::Vector3d d = tcpPose(bundledRobot(), traj.sample(t).q).translation() - p_a;
    worst = std::max(worst, std::hypot(d.x(), d.y()));
  }
  EXPECT_LE(worst, 1e-3);
  std::printf("lift trajectory: TCP within %.3f mm of the line\n", worst * 1e3);
}

// A joint-space circle of radius 0.5 rad in 200 waypoints: blended at every waypoint, the speed
// limited by the curvature (centripetal acceleration).
TEST(TimeParameterizationTest, DenseCurvedPathKeepsSpeedWithinLimits) {
  std::vector<ArmVector> path;
  for (int k = 0; k <= 200; ++k) {
    const double phi = 2 * std::numbers::pi * k / 200;
    ArmVector q = kOverTable;
    q[0] += 0.5 * std::sin(phi);
    q[1] += 0.5 * (1 - std::cos(phi));
    q[5] += 0.3 * std::sin(phi);
    path.push_back(q);
  }
  const sim::JointTrajectory traj = timeParameterize(path, bundledRobot());
  expectValid(traj, path);
  // v^2 / r <= a: about sqrt(8 * 0.5) = 2 rad/s on the circle, so well under two seconds.
  EXPECT_LT(traj.duration(), 2.5);
}

TEST(TimeParameterizationTest, SharpCornersAndDuplicatesWithinLimits) {
  const std::vector<ArmVector> path = cornerPath();
  expectValid(timeParameterize(path, bundledRobot()), path);
}

TEST(TimeParameterizationTest, RandomPathsWithinLimits) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> step(0.0, 0.3);
  for (int n = 0; n < 5; ++n) {
    std::vector<ArmVector> path{kOverTable};
    for (int k = 0; k < 8; ++k) {
      ArmVector d(6);
      for (int j = 0; j < d.size(); ++j) d[j] = step(rng);
      path.push_back(path.back() + d);
    }
    expectValid(timeParameterize(path, bundledRobot()), path);
  }
}

TEST(TimeParameterizationTest, DeterministicAndScaled) {
  const std::vector<ArmVector> path = cornerPath();
  const sim::JointTrajectory a = timeParameterize(path, bundledRobot());
  const sim::JointTrajectory b = timeParameterize(path, bundledRobot());
  ASSERT_EQ(a.points().size(), b.points().size());
  for (size_t i = 0; i < a.points().size(); ++i) {
    EXPECT_EQ(a.points()[i].t, b.points()[i].t);
    EXPECT_EQ(a.points()[i].q, b.points()[i].q);
    EXPECT_EQ(a.points()[i].qd, b.points()[i].qd);
  }
  TimeParameterizationOptions slow;
  slow.velocity_scale = slow.acceleration_scale = 0.25;
  EXPECT_GT(timeParameterize(path, bundledRobot(), slow).duration(), 1.9 * a.duration());
}

TEST(TimeParameterizationTest, SingleWaypointAndBadArguments) {
  const sim::JointTrajectory still = timeParameterize({kOverTable, kOverTable}, bundledRobot());
  ASSERT_EQ(still.points().size(), 1u);
  EXPECT_EQ(still.duration(), 0.0);
  EXPECT_THROW(timeParameterize({}, bundledRobot()), std::invalid_argument);
  EXPECT_THROW(timeParameterize({kOverTable}, ArmVector::Zero(6), ArmVector::Ones(6)),
               std::invalid_argument);
}

}  // namespace
}  // namespace graspsim::planner
