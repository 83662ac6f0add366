#include "perception/cloud.h"

#include <gtest/gtest.h>

#include <cmath>

namespace graspsim::perception {
namespace {

common::PinholeIntrinsics vgaIntrinsics() { return {640, 480, 525.0, 530.0, 319.5, 239.5}; }

// Depth of the plane n . p = d seen through pixel (u, v) of K (camera frame).
float planeDepth(const common::PinholeIntrinsics& K, int u, int v, const Eigen::Vector3d& n, double d) {
  const Eigen::Vector3d ray((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
  return float(d / n.dot(ray));
}

TEST(CloudFromDepth, TiltedPlaneInWorldFrameAndNanWhereNoReturn) {
  const common::PinholeIntrinsics K = vgaIntrinsics();
  const Eigen::Vector3d n_C = Eigen::Vector3d(0.1, -0.3, 1.0).normalized();
  const double d_C = 0.8;  // plane 0.8 m from the optical centre along its normal
  std::vector<float> depth(size_t(K.width * K.height));
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) depth[size_t(v * K.width + u)] = planeDepth(K, u, v, n_C, d_C);
  depth[0] = 0.0f;
  depth[1000] = std::numeric_limits<float>::quiet_NaN();

  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X_WC.translation() = Eigen::Vector3d(0.4, -0.2, 1.3);
  const PointCloud cloud = cloudFromDepth(depth.data(), nullptr, K, X_WC);

  ASSERT_EQ(cloud.width, 640);
  ASSERT_EQ(cloud.height, 480);
  ASSERT_TRUE(cloud.organized());
  ASSERT_EQ(cloud.size(), size_t(640 * 480));
  EXPECT_TRUE(cloud.colors.empty());
  EXPECT_TRUE(std::isnan(cloud.points[0].x()));
  EXPECT_TRUE(std::isnan(cloud.points[1000].z()));

  const Eigen::Vector3d n_W = X_WC.linear() * n_C;
  const double d_W = d_C + n_W.dot(X_WC.translation());
  double worst = 0;
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (i == 0 || i == 1000) continue;
    worst = std::max(worst, std::abs(n_W.dot(cloud.points[i].cast<double>()) - d_W));
  }
  EXPECT_LT(worst, 1e-5);
}

TEST(CloudFromDepth, PixelCentreProjectsBack) {
  const common::PinholeIntrinsics K = vgaIntrinsics();
  std::vector<float> depth(size_t(K.width * K.height), 2.0f);
  std::vector<uint8_t> rgb(depth.size() * 3);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = uint8_t(i % 251);
  const PointCloud cloud = cloudFromDepth(depth.data(), rgb.data(), K, Eigen::Isometry3d::Identity());
  const int u = 17, v = 400;
  const Eigen::Vector3f& p = cloud.points[size_t(v * K.width + u)];
  EXPECT_NEAR(K.fx * p.x() / p.z() + K.cx, u, 1e-4);
  EXPECT_NEAR(K.fy * p.y() / p.z() + K.cy, v, 1e-4);
  EXPECT_FLOAT_EQ(p.z(), 2.0f);
  ASSERT_EQ(cloud.colors.size(), cloud.size());
  const size_t i = size_t(v * K.width + u);
  EXPECT_EQ(cloud.colors[i][0], rgb[3 * i]);
  EXPECT_EQ(cloud.colors[i][2], rgb[3 * i + 2]);
}

}  // namespace
}  // namespace graspsim::perception
