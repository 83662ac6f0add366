// sim/trajectory on its own: the Hermite interpolation between knots, the clamped ends, append,
// and the min-jerk move's timing against the limits it promises. (controller_test checks that a
// min-jerk move is followed; time_parameterization_test the planner's timing of paths.)
#include "sim/trajectory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace graspsim::sim {
namespace {

ArmVector vec(std::initializer_list<double> values) {
  ArmVector v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

// Three knots of two joints at uneven times, moving at their knots: what a planner hands over.
JointTrajectory threeKnots() {
  return JointTrajectory({{0.0, vec({0.0, 1.0}), vec({0.0, 0.0})},
                          {0.3, vec({0.4, 0.7}), vec({1.5, -0.8})},
                          {1.0, vec({-0.2, 0.2}), vec({0.0, 0.0})}});
}

TEST(JointTrajectoryTest, PassesThroughEveryKnotAtItsTimeWithItsVelocity) {
  const JointTrajectory traj = threeKnots();
  // The interior knot, and just either side of it: q and qd are those given, from both segments.
  const TrajectoryPoint& knot = traj.points()[1];
  EXPECT_TRUE(traj.sample(knot.t).q.isApprox(knot.q, 1e-12));
  EXPECT_TRUE(traj.sample(knot.t).qd.isApprox(knot.qd, 1e-12));
  for (double eps : {-1e-7, 1e-7}) {
    const JointSample s = traj.sample(knot.t + eps);
    EXPECT_LT((s.q - knot.q).norm(), 1e-6) << eps;
    EXPECT_LT((s.qd - knot.qd).norm(), 1e-5) << eps;  // continuous velocity across the knot
  }
  EXPECT_TRUE(traj.sample(0.0).q.isApprox(traj.points()[0].q));
  EXPECT_TRUE(traj.sample(1.0).q.isApprox(traj.points()[2].q));
  EXPECT_DOUBLE_EQ(traj.duration(), 1.0);
}

// A cubic Hermite spline reproduces a cubic exactly: knots taken off one cubic (with its exact
// derivative) give that cubic, its derivative and its second derivative everywhere between them.
// A wrong basis function, a missing h scaling of the tangents or of the derivatives breaks this.
TEST(JointTrajectoryTest, KnotsOfACubicReproduceTheCubicAndItsDerivatives) {
  const auto q = [](double t) { return vec({1 - 2 * t + 3 * t * t - t * t * t, 0.5 * t * t * t}); };
  const auto qd = [](double t) { return vec({-2 + 6 * t - 3 * t * t, 1.5 * t * t}); };
  const auto qdd = [](double t) { return vec({6 - 6 * t, 3 * t}); };
  std::vector<TrajectoryPoint> knots;
  for (double t : {0.0, 0.25, 0.9, 1.3, 2.0}) knots.push_back({t, q(t), qd(t)});
  const JointTrajectory traj(knots);
  for (double t = 0.01; t < 2.0; t += 0.037) {
    const JointSample s = traj.sample(t);
    EXPECT_LT((s.q - q(t)).norm(), 1e-12) << t;
    EXPECT_LT((s.qd - qd(t)).norm(), 1e-11) << t;
    EXPECT_LT((s.qdd - qdd(t)).norm(), 1e-9) << t;
  }
}

// Whatever the knots, qd is the derivative of q and qdd that of qd (central differences).
TEST(JointTrajectoryTest, VelocityAndAccelerationAreTheDerivativesOfTheSampledPosition) {
  const JointTrajectory traj = threeKnots();
  constexpr double h = 1e-6;
  for (double t = 0.005; t < 0.995; t += 0.01) {
    if (std::abs(t - 0.3) < 2 * h) continue;  // qdd jumps at a knot; q and qd do not
    const JointSample s = traj.sample(t);
    const ArmVector fd_qd = (traj.sample(t + h).q - traj.sample(t - h).q) / (2 * h);
    const ArmVector fd_qdd = (traj.sample(t + h).qd - traj.sample(t - h).qd) / (2 * h);
    EXPECT_LT((s.qd - fd_qd).norm(), 1e-6) << t;
    EXPECT_LT((s.qdd - fd_qdd).norm(), 1e-4) << t;
  }
}

TEST(JointTrajectoryTest, BeforeTheStartAndAfterTheEndItIsAtItsEndsAtRest) {
  const JointTrajectory traj = threeKnots();
  for (double t : {-5.0, -1e-9}) {
    const JointSample s = traj.sample(t);
    EXPECT_EQ(s.q, traj.points().front().q) << t;
    EXPECT_EQ(s.qd, ArmVector::Zero(2)) << t;
    EXPECT_EQ(s.qdd, ArmVector::Zero(2)) << t;
  }
  for (double t : {1.0 + 1e-9, 100.0}) {
    const JointSample s = traj.sample(t);
    EXPECT_EQ(s.q, traj.points().back().q) << t;
    EXPECT_EQ(s.qd, ArmVector::Zero(2)) << t;
  }
  EXPECT_THROW(JointTrajectory().sample(0.0), std::logic_error);
}

TEST(JointTrajectoryTest, RefusesTimesThatDoNotIncreaseAndKnotsOfOtherSizes) {
  const ArmVector a = vec({0, 0}), b = vec({1, 1});
  EXPECT_THROW(JointTrajectory({{0.0, a, a}, {0.0, b, a}}), std::invalid_argument);
  EXPECT_THROW(JointTrajectory({{0.0, a, a}, {0.5, b, a}, {0.4, b, a}}), std::invalid_argument);
  EXPECT_THROW(JointTrajectory({{0.0, a, a}, {0.5, vec({1, 1, 1}), vec({0, 0, 0})}}), std::invalid_argument);
  EXPECT_THROW(JointTrajectory({{0.0, a, vec({0})}}), std::invalid_argument);  // qd of another size than q
  EXPECT_NO_THROW(JointTrajectory({{0.0, a, a}, {1e-9, b, a}}));
}

// Appending shifts the next trajectory's times by this one's duration and keeps the joining
// knot once: the result is the first, then the second as it was, without a stop at the join.
TEST(JointTrajectoryTest, AppendedTrajectoryFollowsOnAtTheEndOfThisOne) {
  const JointTrajectory first = threeKnots();
  const JointTrajectory second({{0.0, vec({-0.2, 0.2}), vec({0.0, 0.0})},
                                {0.5, vec({0.3, 0.0}), vec({0.2, 0.1})},
                                {0.8, vec({0.5, 0.0}), vec({0.0, 0.0})}});
  JointTrajectory joined = first;
  joined.append(second);
  ASSERT_EQ(joined.points().size(), 5u);
  EXPECT_DOUBLE_EQ(joined.duration(), 1.8);
  for (size_t i = 1; i < joined.points().size(); ++i) EXPECT_GT(joined.points()[i].t, joined.points()[i - 1].t);
  for (double t = 0; t <= 1.8; t += 0.05) {
    const JointSample s = joined.sample(t);
    const JointSample want = t <= 1.0 ? first.sample(t) : second.sample(t - 1.0);
    EXPECT_LT((s.q - want.q).norm(), 1e-12) << t;
    EXPECT_LT((s.qd - want.qd).norm(), 1e-12) << t;
  }
  // Onto nothing it is a copy; nothing appended changes nothing.
  JointTrajectory empty;
  empty.append(second);
  ASSERT_EQ(empty.points().size(), second.points().size());
  EXPECT_EQ(empty.points()[1].t, 0.5);
  joined.append(JointTrajectory());
  EXPECT_EQ(joined.points().size(), 5u);
}

// The largest peak speed and acceleration over all joints of a trajectory, sampled finely.
struct Peaks {
  double velocity = 0, acceleration = 0;
};
Peaks peaksOf(const JointTrajectory& traj) {
  Peaks p;
  for (double t = 0; t <= traj.duration(); t += 0.0005) {
    const JointSample s = traj.sample(t);
    p.velocity = std::max(p.velocity, s.qd.cwiseAbs().maxCoeff());
    p.acceleration = std::max(p.acceleration, s.qdd.cwiseAbs().maxCoeff());
  }
  return p;
}

// "The shortest duration within the limits": one of the two limits (scaled) is reached. A long
// move is bound by the speed limit, a short one by the acceleration limit.
TEST(MinJerkMoveTest, IsAsFastAsTheScaledLimitsAllow) {
  const ArmVector q0 = vec({0.1, -1.0, 0.5, 0, 0, 0});
  for (double scale : {1.0, 0.5, 0.2}) {
    const double v = kMaxJointVelocity * scale, a = kMaxJointAcceleration * scale;
    const Peaks long_move = peaksOf(minJerkMove(q0, q0 + vec({3.0, 0.5, -1.0, 0, 0, 2.0}), scale));
    EXPECT_NEAR(long_move.velocity / v, 1.0, 0.002) << scale;
    EXPECT_LE(long_move.acceleration, a * 1.05) << scale;
    const Peaks short_move = peaksOf(minJerkMove(q0, q0 + vec({0, 0.3, 0, 0, -0.1, 0}), scale));
    EXPECT_LE(short_move.velocity, v * 1.001) << scale;
    // Hermite knots every 10 ms make the sampled acceleration piecewise linear: within 5 %.
    EXPECT_NEAR(short_move.acceleration / a, 1.0, 0.05) << scale;
  }
}

// A straight line in joint space: every joint is at the same fraction of its change at any
// time, from rest to rest, with knots at most knot_dt apart, ending exactly at q1.
TEST(MinJerkMoveTest, IsAStraightLineInJointSpaceFromRestToRest) {
  const ArmVector q0 = vec({0.0, -1.5, 1.5, -1.5, -1.5, 0.0}), q1 = vec({0.8, -1.2, 1.0, -1.5, -1.0, 2.0});
  const ArmVector delta = q1 - q0;
  const JointTrajectory traj = minJerkMove(q0, q1, 0.5, 0.02);
  ASSERT_GE(traj.points().size(), 3u);
  EXPECT_EQ(traj.points().front().q, q0);
  EXPECT_EQ(traj.points().back().q, q1);
  EXPECT_EQ(traj.points().front().qd, ArmVector::Zero(6));
  EXPECT_LT(traj.points().back().qd.norm(), 1e-12);
  for (size_t i = 1; i < traj.points().size(); ++i) {
    EXPECT_LE(traj.points()[i].t - traj.points()[i - 1].t, 0.02 + 1e-12) << i;
  }
  for (double t = 0; t <= traj.duration(); t += 0.013) {
    const JointSample s = traj.sample(t);
    const double fraction = (s.q - q0).dot(delta) / delta.squaredNorm();
    EXPECT_LT((s.q - (q0 + fraction * delta)).norm(), 1e-9) << t;
    EXPECT_GE(fraction, -1e-9) << t;
    EXPECT_LE(fraction, 1 + 1e-9) << t;
  }
}

TEST(MinJerkMoveTest, ANullMoveStaysAndATinyOneTakesTheMinimumTime) {
  const ArmVector q = vec({0.1, 0.2, 0.3, 0.4, 0.5, 0.6});
  const JointTrajectory still = minJerkMove(q, q);
  ASSERT_EQ(still.points().size(), 1u);
  EXPECT_EQ(still.duration(), 0.0);
  EXPECT_EQ(still.sample(0.3).q, q);
  // A microradian would otherwise take microseconds: the controller gets at least 50 ms.
  EXPECT_DOUBLE_EQ(minJerkMove(q, q + vec({1e-6, 0, 0, 0, 0, 0})).duration(), 0.05);
  EXPECT_THROW(minJerkMove(q, vec({0, 0, 0, 0, 0, 0, 0})), std::invalid_argument);
  EXPECT_THROW(minJerkMove(ArmVector(), ArmVector()), std::invalid_argument);
}

}  // namespace
}  // namespace graspsim::sim
