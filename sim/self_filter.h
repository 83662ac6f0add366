// Robot self-filter for depth clouds: the robot knows its own configuration, so points on its
// links are removed before perception sees them (otherwise the arm shows up as an obstacle).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "sim/scene.h"

namespace graspsim::sim {

// Sets to NaN every point (world frame) within `margin` of a robot geom at the world's current
// state (after forward or step). Returns the number of points removed.
int removeRobotPoints(const World& world, std::vector<Eigen::Vector3f>& points_W, double margin = 0.02);

}  // namespace graspsim::sim
