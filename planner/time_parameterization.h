// Time parameterization of a joint-space waypoint path within per-joint velocity and
// acceleration limits, as a sim::JointTrajectory that starts and ends at rest and has a knot at
// every waypoint.
//
// The geometric path is a C1 piecewise-cubic curve q(s) through the waypoints, s the cumulative
// joint-space (Euclidean) length. Where consecutive segments turn by at most max_blend_angle
// the tangent at the waypoint is the blend of the two (the motion keeps its speed through it);
// at sharper turns the motion stops, and a segment between two such waypoints stays straight
// (an OMPL path's corners need that: its straight segments are what was checked). A speed
// profile s_dot(s) on a grid along s follows from the limits
//   |q'(s) s_dot| <= v_max,  |q'(s) s_ddot + q''(s) s_dot^2| <= a_max
// by a forward (acceleration) and a backward (deceleration) pass over s_dot^2, as in
// numerical-integration TOPP; knots are placed at every grid point and at most knot_dt apart.
#pragma once

#include <vector>

#include "planner/robot_model.h"
#include "sim/trajectory.h"

namespace graspsim::planner {

struct TimeParameterizationOptions {
  double velocity_scale = 1.0;      // of the velocity limits, (0, 1]
  double acceleration_scale = 1.0;  // of the acceleration limits, (0, 1]
  double max_blend_angle = 0.1;     // rad between consecutive segments kept at speed
  double path_resolution = 0.01;    // grid step along s, rad
  double knot_dt = 0.005;           // s, largest time between knots
};

// Throws std::invalid_argument on an empty path, non-positive limits, bad options or waypoints
// and limits of different joint counts.
// Consecutive duplicate waypoints share a knot.
sim::JointTrajectory timeParameterize(const std::vector<ArmVector>& waypoints,
                                      const ArmVector& velocity_limits,
                                      const ArmVector& acceleration_limits,
                                      const TimeParameterizationOptions& options = {});
inline sim::JointTrajectory timeParameterize(const std::vector<ArmVector>& waypoints,
                                             const RobotModel& model,
                                             const TimeParameterizationOptions& options = {}) {
  return timeParameterize(waypoints, model.velocity_limits, model.acceleration_limits, options);
}

}  // namespace graspsim::planner
