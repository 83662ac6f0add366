// Surface normals by principal component analysis of each point's neighbourhood.
#pragma once

#include <vector>

#include "perception/cloud.h"

namespace graspsim::perception {

struct NormalOptions {
  // Organized clouds: the neighbourhood is every pixel_step-th pixel of the (2 half_window + 1)^2
  // window around the point, minus pixels farther than max_neighbour_distance in 3D (so that
  // depth edges do not blend the foreground into the background).
  int half_window = 4;
  int pixel_step = 2;
  float max_neighbour_distance = 0.015f;  // m
  // Unorganized clouds: the k nearest selected points (nanoflann k-d tree).
  int k = 30;
  int min_neighbours = 5;  // fewer (point itself included) -> no normal
};

// Unit normal of every selected point, oriented toward `viewpoint` (same frame as the cloud);
// NaN for points not selected or with too few neighbours. Neighbours are selected points only.
// Returned vector has cloud.size() entries.
std::vector<Eigen::Vector3f> estimateNormals(const PointCloud& cloud, const std::vector<int>& indices,
                                             const Eigen::Vector3f& viewpoint, const NormalOptions& options = {});

}  // namespace graspsim::perception
