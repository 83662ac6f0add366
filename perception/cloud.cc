#include "perception/cloud.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace graspsim::perception {

PointCloud cloudFromDepth(const float* depth_m, const uint8_t* rgb, const common::PinholeIntrinsics& K,
                          const Eigen::Isometry3d& X_WC) {
  if (K.width <= 0 || K.height <= 0 || K.fx == 0 || K.fy == 0) {
    throw std::invalid_argument("cloudFromDepth: intrinsics need width, height > 0 and fx, fy != 0");
  }
  PointCloud cloud;
  cloud.width = K.width;
  cloud.height = K.height;
  const size_t n = size_t(K.width) * size_t(K.height);
  cloud.points.resize(n);
  if (rgb != nullptr) {
    cloud.colors.resize(n);
    for (size_t i = 0; i < n; ++i) cloud.colors[i] = {rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]};
  }

  // The ray of pixel (u, v) at unit depth is ((u - cx)/fx, (v - cy)/fy, 1): precompute the two
  // factors per column and per row, and fold the rotation into them so that a point costs one
  // multiply-add per coordinate: p_W = z * (rx[u] + ry[v] + R e_z) + t.
  const Eigen::Matrix3f R = X_WC.rotation().cast<float>();
  const Eigen::Vector3f t = X_WC.translation().cast<float>();
  std::vector<Eigen::Vector3f> ray_u(size_t(K.width));
  for (int u = 0; u < K.width; ++u) ray_u[size_t(u)] = R.col(0) * float((u - K.cx) / K.fx);
  const Eigen::Vector3f nan_point = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());

  for (int v = 0; v < K.height; ++v) {
    const Eigen::Vector3f ray_v = R.col(1) * float((v - K.cy) / K.fy) + R.col(2);
    const size_t row = size_t(v) * size_t(K.width);
    for (int u = 0; u < K.width; ++u) {
      const float z = depth_m[row + size_t(u)];
      cloud.points[row + size_t(u)] =
          (z > 0 && std::isfinite(z)) ? Eigen::Vector3f(z * (ray_u[size_t(u)] + ray_v) + t) : nan_point;
    }
  }
  return cloud;
}

}  // namespace graspsim::perception
