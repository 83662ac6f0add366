#include "perception/filters.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "perception/normals.h"

namespace graspsim::perception {
namespace {

const float kNan = std::numeric_limits<float>::quiet_NaN();

PointCloud unorganized(std::vector<Eigen::Vector3f> points) {
  PointCloud cloud;
  cloud.width = int(points.size());
  cloud.height = 1;
  cloud.points = std::move(points);
  return cloud;
}

// Organized view of two fronto-parallel planes: the left half at 0.6 m, the right at 1.0 m.
PointCloud steppedWall() {
  const common::PinholeIntrinsics K{160, 120, 150.0, 150.0, 79.5, 59.5};
  std::vector<float> depth(size_t(K.width * K.height));
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) depth[size_t(v * K.width + u)] = u < K.width / 2 ? 0.6f : 1.0f;
  depth[5 * 160 + 5] = 0;
  return cloudFromDepth(depth.data(), nullptr, K, Eigen::Isometry3d::Identity());
}

TEST(Filters, CropBoxAndPassThroughSkipNan) {
  const PointCloud cloud = unorganized({{0, 0, 0.5f}, {kNan, kNan, kNan}, {0, 0, 2}, {0.3f, 0, 1}, {1, 1, 1}});
  EXPECT_EQ(passThrough(cloud, 2, 0, 1.5f), (std::vector<int>{0, 3, 4}));
  EXPECT_EQ(cropBox(cloud, Eigen::AlignedBox3f(Eigen::Vector3f(-0.5f, -0.5f, 0), Eigen::Vector3f(0.5f, 0.5f, 1.5f))),
            (std::vector<int>{0, 3}));
  EXPECT_EQ(finiteIndices(cloud).size(), 4u);
  const PointCloud picked = extract(cloud, {3, 0});
  EXPECT_EQ(picked.size(), 2u);
  EXPECT_EQ(picked.points[0], cloud.points[3]);
}

TEST(Filters, VoxelGridAveragesEachVoxel) {
  PointCloud cloud = unorganized({{0.01f, 0.01f, 0.01f}, {0.03f, 0.05f, 0.07f}, {0.15f, 0.01f, 0.01f}, {kNan, 0, 0}});
  cloud.colors = {{{10, 20, 30}}, {{30, 40, 50}}, {{0, 0, 0}}, {{1, 1, 1}}};
  const PointCloud grid = voxelGrid(cloud, 0.1f);
  ASSERT_EQ(grid.size(), 2u);
  EXPECT_TRUE(grid.points[0].isApprox(Eigen::Vector3f(0.02f, 0.03f, 0.04f), 1e-5f));
  EXPECT_EQ(grid.colors[0], (std::array<uint8_t, 3>{20, 30, 40}));
  EXPECT_TRUE(grid.points[1].isApprox(cloud.points[2]));
  EXPECT_EQ(voxelGrid(unorganized({{-0.01f, 0, 0}, {0.01f, 0, 0}}), 0.1f).size(), 2u) << "cells split at zero";
}

TEST(Filters, StatisticalOutlierRemovalDropsIsolatedPoints) {
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) points.emplace_back(0.005f * float(i), 0.005f * float(j), 1.0f);
  const int first_outlier = int(points.size());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> far(0.5f, 1.0f);
  for (int i = 0; i < 20; ++i) points.emplace_back(far(rng), far(rng), 1.0f + far(rng));
  const PointCloud cloud = unorganized(points);
  const std::vector<int> kept = removeStatisticalOutliers(cloud, finiteIndices(cloud));
  int outliers_kept = 0;
  for (int i : kept) outliers_kept += i >= first_outlier;
  EXPECT_EQ(outliers_kept, 0);
  EXPECT_GT(kept.size(), 1400u);
}

TEST(Normals, OrganizedWindowFacesCameraAndRespectsDepthEdges) {
  const PointCloud cloud = steppedWall();
  const std::vector<Eigen::Vector3f> normals = estimateNormals(cloud, finiteIndices(cloud), Eigen::Vector3f::Zero());
  ASSERT_EQ(normals.size(), cloud.size());
  EXPECT_TRUE(std::isnan(normals[5 * 160 + 5].x()));
  double worst_deg = 0;
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (i == 5 * 160 + 5) continue;
    worst_deg = std::max(worst_deg, std::acos(std::min(1.0f, -normals[i].z())) * 180 / std::numbers::pi);
  }
  EXPECT_LT(worst_deg, 0.5) << "normals at the step edge must not mix the two depths";
}

TEST(Normals, UnorganizedKnnOnATiltedPlane) {
  const Eigen::Vector3f n = Eigen::Vector3f(0.2f, -0.5f, -1).normalized();
  const Eigen::Vector3f u = n.unitOrthogonal(), v = n.cross(u);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) points.push_back(Eigen::Vector3f(0, 0, 1) + 0.01f * (float(i) * u + float(j) * v));
  const PointCloud cloud = unorganized(points);
  const std::vector<Eigen::Vector3f> normals = estimateNormals(cloud, finiteIndices(cloud), Eigen::Vector3f::Zero());
  for (const auto& normal : normals) ASSERT_GT(normal.dot(n), 0.9999f);
}

}  // namespace
}  // namespace graspsim::perception
