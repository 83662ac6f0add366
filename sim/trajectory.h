// Time-stamped joint trajectories for the arm, evaluated with cubic Hermite interpolation
// (continuous position and velocity), and min-jerk point-to-point moves within limits. Paths
// through many waypoints are timed by planner/time_parameterization.
#pragma once

#include <vector>

#include "sim/scene.h"

namespace graspsim::sim {

constexpr double kMaxJointVelocity = 3.14;      // rad/s, UR5e
constexpr double kMaxJointAcceleration = 8.0;   // rad/s^2, a conservative robot parameter

struct TrajectoryPoint {
  double t = 0.0;  // s, from the trajectory's start
  ArmVector q;     // rad
  ArmVector qd;    // rad/s, as many as q
};

struct JointSample {
  ArmVector q, qd, qdd;
};

class JointTrajectory {
 public:
  JointTrajectory() = default;
  // Times strictly increasing; every q and qd of one size (the arm's joint count).
  explicit JointTrajectory(std::vector<TrajectoryPoint> points);

  bool empty() const { return points_.empty(); }
  double duration() const { return points_.empty() ? 0.0 : points_.back().t; }
  const std::vector<TrajectoryPoint>& points() const { return points_; }
  // Clamped to the ends: before 0 the first point, after the end the last one (at rest).
  JointSample sample(double t) const;
  // Appends another trajectory that starts where this one ends.
  void append(const JointTrajectory& next);

 private:
  std::vector<TrajectoryPoint> points_;
};

// Straight line in joint space with a min-jerk (quintic) time scaling: starts and ends at rest,
// duration the shortest that keeps every joint within the velocity and acceleration limits
// (scaled by speed_scale in (0, 1]), knots every knot_dt seconds. q0 and q1 of one size.
JointTrajectory minJerkMove(const ArmVector& q0, const ArmVector& q1, double speed_scale = 0.5,
                            double knot_dt = 0.01);

}  // namespace graspsim::sim
