#include "perception/filters.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "perception/kdtree.h"

namespace graspsim::perception {

std::vector<int> finiteIndices(const PointCloud& cloud) {
  std::vector<int> indices;
  indices.reserve(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (isFinite(cloud.points[i])) indices.push_back(int(i));
  }
  return indices;
}

std::vector<int> cropBox(const PointCloud& cloud, const Eigen::AlignedBox3f& box) {
  std::vector<int> indices;
  for (size_t i = 0; i < cloud.size(); ++i) {
    // NaN compares false, so invalid points never pass.
    const Eigen::Vector3f& p = cloud.points[i];
    if ((p.array() >= box.min().array()).all() && (p.array() <= box.max().array()).all()) indices.push_back(int(i));
  }
  return indices;
}

std::vector<int> passThrough(const PointCloud& cloud, int axis, float min, float max) {
  std::vector<int> indices;
  for (size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (isFinite(p) && p[axis] >= min && p[axis] <= max) indices.push_back(int(i));
  }
  return indices;
}

PointCloud extract(const PointCloud& cloud, const std::vector<int>& indices) {
  PointCloud out;
  out.width = int(indices.size());
  out.height = 1;
  out.points.reserve(indices.size());
  for (int i : indices) out.points.push_back(cloud.points[size_t(i)]);
  if (!cloud.colors.empty()) {
    out.colors.reserve(indices.size());
    for (int i : indices) out.colors.push_back(cloud.colors[size_t(i)]);
  }
  return out;
}

PointCloud voxelGrid(const PointCloud& cloud, float leaf) {
  // Sort (voxel key, point) pairs and average each run: no hash map, deterministic order.
  std::vector<std::pair<uint64_t, int>> keyed;
  keyed.reserve(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!isFinite(p)) continue;
    uint64_t key = 0;
    for (int d = 0; d < 3; ++d) {
      // 21 bits per axis, offset so that negative cells stay distinct: +-1 km at 1 mm leaves.
      const int64_t cell = int64_t(std::floor(p[d] / leaf)) + (int64_t(1) << 20);
      key = (key << 21) | (uint64_t(std::clamp<int64_t>(cell, 0, (int64_t(1) << 21) - 1)));
    }
    keyed.emplace_back(key, int(i));
  }
  std::sort(keyed.begin(), keyed.end());

  PointCloud out;
  out.height = 1;
  const bool with_color = !cloud.colors.empty();
  for (size_t begin = 0; begin < keyed.size();) {
    size_t end = begin;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Vector3d color_sum = Eigen::Vector3d::Zero();
    for (; end < keyed.size() && keyed[end].first == keyed[begin].first; ++end) {
      const size_t i = size_t(keyed[end].second);
      sum += cloud.points[i].cast<double>();
      if (with_color) color_sum += Eigen::Vector3d(cloud.colors[i][0], cloud.colors[i][1], cloud.colors[i][2]);
    }
    const double n = double(end - begin);
    out.points.push_back((sum / n).cast<float>());
    if (with_color) {
      const Eigen::Vector3d c = (color_sum / n).array().round();
      out.colors.push_back({uint8_t(c[0]), uint8_t(c[1]), uint8_t(c[2])});
    }
    begin = end;
  }
  out.width = int(out.points.size());
  return out;
}

std::vector<int> removeStatisticalOutliers(const PointCloud& cloud, const std::vector<int>& indices, int k,
                                           double stddev_mul) {
  if (indices.size() < 2 || k < 1) return indices;
  const KdTree tree(cloud, indices);
  const size_t wanted = std::min(size_t(k) + 1, indices.size());  // +1: the point itself
  std::vector<uint32_t> neighbours(wanted);
  std::vector<float> sq_distances(wanted);
  std::vector<double> mean_distance(indices.size());
  for (size_t i = 0; i < indices.size(); ++i) {
    const size_t found = tree.nearest(cloud.points[size_t(indices[i])], wanted, neighbours.data(), sq_distances.data());
    double sum = 0;
    for (size_t j = 1; j < found; ++j) sum += std::sqrt(double(sq_distances[j]));
    mean_distance[i] = sum / double(found - 1);
  }
  const double mean = std::accumulate(mean_distance.begin(), mean_distance.end(), 0.0) / double(indices.size());
  double sq_sum = 0;
  for (double d : mean_distance) sq_sum += (d - mean) * (d - mean);
  const double stddev = std::sqrt(sq_sum / double(indices.size() - 1));
  const double limit = mean + stddev_mul * stddev;

  std::vector<int> kept;
  kept.reserve(indices.size());
  for (size_t i = 0; i < indices.size(); ++i) {
    if (mean_distance[i] <= limit) kept.push_back(indices[i]);
  }
  return kept;
}

}  // namespace graspsim::perception
