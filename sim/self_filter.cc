#include "sim/self_filter.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace graspsim::sim {

int removeRobotPoints(const RgbdFrame& frame, std::vector<Eigen::Vector3f>& points) {
  if (frame.robot_mask.size() != points.size()) {
    throw std::invalid_argument("removeRobotPoints: " + std::to_string(points.size()) + " points for a mask of " +
                                std::to_string(frame.robot_mask.size()) + " pixels");
  }
  int removed = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (frame.robot_mask[i] == 0 || !std::isfinite(points[i].x())) continue;
    points[i].setConstant(std::numeric_limits<float>::quiet_NaN());
    ++removed;
  }
  return removed;
}

}  // namespace graspsim::sim
