// Euclidean clustering (connected components under a distance tolerance).
#pragma once

#include <vector>

#include "perception/cloud.h"

namespace graspsim::perception {

struct ClusterOptions {
  float tolerance = 0.01f;  // m: points closer than this are in the same cluster
  int min_size = 150;
  int max_size = 200000;
  // Organized clouds: neighbours are searched in the (2 pixel_radius + 1)^2 image window (then
  // tested against the tolerance in 3D) instead of a k-d tree: ~20x faster, and it bridges
  // holes of up to pixel_radius - 1 invalid pixels. 0 forces the k-d tree.
  int pixel_radius = 4;
};

// Clusters of the selected points with min_size..max_size members, largest first (ties in
// discovery order), members in ascending index order.
std::vector<std::vector<int>> euclideanClusters(const PointCloud& cloud, const std::vector<int>& indices,
                                                const ClusterOptions& options = {});

}  // namespace graspsim::perception
