// Point clouds and their construction from a depth image.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <graspsim/perception.h>

#include "common/pinhole_intrinsics.h"

namespace graspsim::perception {

// The public API's cloud (include/graspsim/perception.h): what a detector or grasp generator of
// a plugin is handed is perception's own, with no copy.
using PointCloud = graspsim::PointCloud;

// Depth image (row-major, row 0 at the top, metres, 0 or non-finite = no return), optional RGB
// (row-major, 3 bytes per pixel, may be nullptr) -> organized cloud in the frame X_WC maps into
// (X_WC: pose of the optical frame in the world; identity gives the camera frame).
PointCloud cloudFromDepth(const float* depth_m, const uint8_t* rgb, const common::PinholeIntrinsics& K,
                          const Eigen::Isometry3d& X_WC);

// True when all three coordinates are finite (invalid organized points are NaN).
inline bool isFinite(const Eigen::Vector3f& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

}  // namespace graspsim::perception
