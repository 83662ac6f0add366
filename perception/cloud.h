// Point clouds and their construction from a depth image.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/pinhole_intrinsics.h"

namespace graspsim::perception {

struct PointCloud {
  int width = 0, height = 0;  // organized: width*height points in image order; unorganized: height 1
  std::vector<Eigen::Vector3f> points;         // NaN for invalid points of an organized cloud
  std::vector<std::array<uint8_t, 3>> colors;  // empty, or one RGB per point
  bool organized() const { return height > 1; }
  size_t size() const { return points.size(); }
};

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
