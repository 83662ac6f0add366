#include "perception/clustering.h"

#include <algorithm>

#include "perception/kdtree.h"

namespace graspsim::perception {
namespace {

// Grows clusters breadth-first from each unassigned selected point; `forEachNeighbour(i, f)`
// calls f(j) for the selected points j within the tolerance of point i. `state` is indexed by
// cloud index: 0 not selected, 1 selected and unassigned, 2 assigned.
template <typename NeighbourSearch>
std::vector<std::vector<int>> growClusters(const std::vector<int>& indices, std::vector<uint8_t>& state,
                                           const ClusterOptions& options, NeighbourSearch forEachNeighbour) {
  std::vector<std::vector<int>> clusters;
  std::vector<int> cluster;
  for (int seed : indices) {
    if (state[size_t(seed)] != 1) continue;
    state[size_t(seed)] = 2;
    cluster.assign(1, seed);
    for (size_t next = 0; next < cluster.size(); ++next) {
      forEachNeighbour(cluster[next], [&](int j) {
        if (state[size_t(j)] != 1) return;
        state[size_t(j)] = 2;
        cluster.push_back(j);
      });
    }
    if (int(cluster.size()) >= options.min_size && int(cluster.size()) <= options.max_size) {
      std::sort(cluster.begin(), cluster.end());
      clusters.push_back(cluster);
    }
  }
  return clusters;
}

}  // namespace

std::vector<std::vector<int>> euclideanClusters(const PointCloud& cloud, const std::vector<int>& indices,
                                                const ClusterOptions& options) {
  std::vector<uint8_t> state(cloud.size(), 0);
  for (int i : indices) state[size_t(i)] = 1;
  std::vector<std::vector<int>> clusters;
  if (cloud.organized() && options.pixel_radius > 0) {
    const float sq_tolerance = options.tolerance * options.tolerance;
    const int r = options.pixel_radius;
    clusters = growClusters(indices, state, options, [&](int i, auto&& visit) {
      const int u0 = i % cloud.width, v0 = i / cloud.width;
      const Eigen::Vector3f& p = cloud.points[size_t(i)];
      for (int v = std::max(0, v0 - r); v <= std::min(cloud.height - 1, v0 + r); ++v) {
        for (int u = std::max(0, u0 - r); u <= std::min(cloud.width - 1, u0 + r); ++u) {
          const int j = v * cloud.width + u;
          if (state[size_t(j)] == 1 && (cloud.points[size_t(j)] - p).squaredNorm() <= sq_tolerance) visit(j);
        }
      }
    });
  } else if (!indices.empty()) {
    const KdTree tree(cloud, indices);
    std::vector<std::pair<uint32_t, float>> matches;
    clusters = growClusters(indices, state, options, [&](int i, auto&& visit) {
      tree.withinRadius(cloud.points[size_t(i)], options.tolerance, matches);
      for (const auto& match : matches) visit(int(match.first));
    });
  }
  std::stable_sort(clusters.begin(), clusters.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return clusters;
}

}  // namespace graspsim::perception
