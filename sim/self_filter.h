// Robot self-filter for depth clouds: the robot knows where it is, so points on its links are
// removed before perception sees them (otherwise the arm shows up as an obstacle).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "sim/camera.h"

namespace graspsim::sim {

// Sets to NaN every point of the organized cloud of `frame` (one point per pixel, row-major)
// whose pixel shows a robot geom (RgbdFrame::robot_mask, MuJoCo's segmentation: exact for any
// geometry). Returns the number of points removed. Throws std::invalid_argument if the sizes
// differ.
int removeRobotPoints(const RgbdFrame& frame, std::vector<Eigen::Vector3f>& points);

}  // namespace graspsim::sim
