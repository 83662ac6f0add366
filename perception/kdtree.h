// k-d tree over a subset of a cloud's points (nanoflann). Internal to graspsim_perception:
// include it from .cc files only, so that nanoflann stays a private dependency.
#pragma once

#include <nanoflann.hpp>

#include <cstdint>
#include <utility>
#include <vector>

#include "perception/cloud.h"

namespace graspsim::perception {

class KdTree {
 public:
  // Indexes cloud.points[indices[i]]; both must outlive the tree. Results are cloud indices.
  KdTree(const PointCloud& cloud, const std::vector<int>& indices)
      : dataset_{cloud, indices}, index_(3, dataset_, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {}

  // The k nearest indexed points (the query point itself included if indexed), nearest first;
  // returns how many were found (< k only when fewer points are indexed).
  size_t nearest(const Eigen::Vector3f& query, size_t k, uint32_t* positions, float* sq_distances) const {
    const size_t found = index_.knnSearch(query.data(), k, positions, sq_distances);
    for (size_t i = 0; i < found; ++i) positions[i] = uint32_t(dataset_.indices[positions[i]]);
    return found;
  }

  // All indexed points within `radius` (unsorted); `matches` is reused to avoid allocation.
  void withinRadius(const Eigen::Vector3f& query, float radius, std::vector<std::pair<uint32_t, float>>& matches) const {
    matches.clear();
    nanoflann::SearchParams params;
    params.sorted = false;
    index_.radiusSearch(query.data(), radius * radius, matches, params);
    for (auto& match : matches) match.first = uint32_t(dataset_.indices[match.first]);
  }

 private:
  struct Dataset {
    const PointCloud& cloud;
    const std::vector<int>& indices;
    size_t kdtree_get_point_count() const { return indices.size(); }
    float kdtree_get_pt(size_t i, size_t dim) const { return cloud.points[size_t(indices[i])][int(dim)]; }
    template <class BoundingBox>
    bool kdtree_get_bbox(BoundingBox&) const { return false; }
  };
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Dataset>, Dataset, 3, uint32_t>;

  Dataset dataset_;
  Index index_;
};

}  // namespace graspsim::perception
