// Point selection and resampling. Selections are lists of point indices into a cloud, so that an
// organized cloud keeps its image structure (for image-space normals) while steps narrow it down.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "perception/cloud.h"

namespace graspsim::perception {

// Indices of all finite points.
std::vector<int> finiteIndices(const PointCloud& cloud);

// Indices of the finite points inside `box` (bounds inclusive).
std::vector<int> cropBox(const PointCloud& cloud, const Eigen::AlignedBox3f& box);

// Indices of the finite points whose coordinate `axis` (0 x, 1 y, 2 z) lies in [min, max].
std::vector<int> passThrough(const PointCloud& cloud, int axis, float min, float max);

// Unorganized cloud of the selected points (colours kept when present).
PointCloud extract(const PointCloud& cloud, const std::vector<int>& indices);

// One point per occupied cubic voxel of edge `leaf` (m): the centroid of its finite points,
// colour averaged. Output is unorganized and ordered by voxel, so it is deterministic.
PointCloud voxelGrid(const PointCloud& cloud, float leaf);

// PCL's StatisticalOutlierRemoval: keeps the selected points whose mean distance to their k
// nearest selected neighbours is at most mean + stddev_mul * stddev of those mean distances.
std::vector<int> removeStatisticalOutliers(const PointCloud& cloud, const std::vector<int>& indices, int k = 50,
                                           double stddev_mul = 1.0);

}  // namespace graspsim::perception
