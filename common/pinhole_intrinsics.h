// A pinhole camera's intrinsics: what a render gives (sim/camera), what a cloud is back-projected
// with (perception) and what the scenario's view checks use.
#pragma once

#include <Eigen/Core>

namespace graspsim::common {

struct PinholeIntrinsics {
  int width = 0, height = 0;
  // Pixel-index convention: pixel (u, v)'s centre is at u = fx x/z + cx, v = fy y/z + cy for an
  // optical-frame point (x right, y down, z forward).
  double fx = 0, fy = 0, cx = 0, cy = 0;
  static PinholeIntrinsics fromFovy(int width, int height, double fovy_deg);
  Eigen::Matrix3d K() const;
};

}  // namespace graspsim::common
