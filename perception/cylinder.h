// Cylinder detection by RANSAC with normals (PCL's SACMODEL_CYLINDER weighting), refined by
// Levenberg-Marquardt on the inliers.
#pragma once

#include <optional>
#include <random>
#include <vector>

#include "perception/cloud.h"
#include "perception/plane.h"

namespace graspsim::perception {

struct Cylinder {
  Eigen::Vector3f axis = Eigen::Vector3f::UnitZ();  // unit; toward axis_direction, else the viewpoint
  Eigen::Vector3f center = Eigen::Vector3f::Zero(); // on the axis, middle of the extent
  float radius = 0;                                 // m
  float height = 0;  // m, extent along the axis of the selected points near the surface
  std::vector<int> inliers;                         // cloud indices
  float rms = 0;         // m, RMS point-to-surface distance of the inliers
  float coverage = 0;    // fraction of 10-degree sectors around the axis holding inliers (<= ~0.5 from one view)
  float confidence = 0;  // [0, 1]: inlier fraction x coverage factor x fit quality
};

struct CylinderOptions {
  int iterations = 1000;
  // PCL's inlier distance: w * (angle between point normal and surface normal, rad, in
  // [0, pi/2]) + (1 - w) * |distance to axis - radius| (m), compared to distance_threshold.
  float normal_distance_weight = 0.1f;
  float distance_threshold = 0.015f;
  float min_radius = 0.005f, max_radius = 0.1f;  // m
  // Optional axis constraint: within max_axis_angle_deg of +-axis_direction.
  std::optional<Eigen::Vector3f> axis_direction;
  float max_axis_angle_deg = 15;
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();  // orients the axis when unconstrained
  int score_sample_size = 2000;  // hypotheses are scored on a random subset of this size
  int refine_rounds = 3;         // least-squares refit, inliers recomputed each round
  int min_inliers = 100;
  float full_coverage = 0.4f;  // coverage that earns the full coverage factor of the confidence
};

// Fits one cylinder to the selected points (normals: one per cloud point, NaN where unknown).
// nullopt when no hypothesis within the radius and axis limits reaches min_inliers. Same input
// and generator state -> same result.
std::optional<Cylinder> fitCylinder(const PointCloud& cloud, const std::vector<Eigen::Vector3f>& normals,
                                    const std::vector<int>& indices, const CylinderOptions& options,
                                    std::mt19937_64& rng);

// A cylinder standing on `table` from its top disc `top` (a face parallel to the table, as a
// camera above sees a can): a circle fitted to the disc's outline (the convex hull of its
// inliers, outlineOf in box.h), widened by a quarter of the sampling pitch (how far inside the
// edge the outermost samples lie on average: half a pitch overshot by 0.66 mm on 100 lids,
// bench/RESULTS.md), and the height of the disc above the table. Inliers, rms and confidence are left for the caller, which judges the fit on
// the whole cluster. nullopt when the outline has no circle.
std::optional<Cylinder> cylinderFromTop(const Plane& top, const std::vector<Eigen::Vector3f>& outline,
                                        const Plane& table);

// Signed distance from p to the closed cylinder's surface (side and both discs): negative inside.
float signedDistance(const Cylinder& cylinder, const Eigen::Vector3f& p);

}  // namespace graspsim::perception
