#include "common/pinhole_intrinsics.h"

#include <cmath>
#include <numbers>

namespace graspsim::common {

PinholeIntrinsics PinholeIntrinsics::fromFovy(int width, int height, double fovy_deg) {
  PinholeIntrinsics k;
  k.width = width;
  k.height = height;
  // MuJoCo sets the vertical frustum from fovy and the horizontal one from the aspect ratio, so
  // pixels are square.
  k.fy = 0.5 * height / std::tan(0.5 * fovy_deg * std::numbers::pi / 180.0);
  k.fx = k.fy;
  k.cx = 0.5 * width - 0.5;
  k.cy = 0.5 * height - 0.5;
  return k;
}

Eigen::Matrix3d PinholeIntrinsics::K() const {
  Eigen::Matrix3d K;
  K << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return K;
}

}  // namespace graspsim::common
