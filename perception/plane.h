// Dominant plane (the table) by RANSAC with a normal-angle test, refined by least squares.
#pragma once

#include <optional>
#include <random>
#include <vector>

#include "perception/cloud.h"

namespace graspsim::perception {

// normal . p + d = 0, |normal| = 1, normal pointing to the viewpoint's side.
struct Plane {
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();
  float d = 0;
  std::vector<int> inliers;  // cloud indices
  float signedDistance(const Eigen::Vector3f& p) const { return normal.dot(p) + d; }
};

struct PlaneOptions {
  int iterations = 200;
  float distance_threshold = 0.012f;  // m
  float max_normal_angle_deg = 20;    // between a point's normal and the plane's
  // Hypotheses are scored on this many randomly chosen points (the whole selection if smaller),
  // the final inliers on all: the cost of RANSAC no longer grows with the cloud.
  int score_sample_size = 5000;
  int refine_rounds = 3;  // least-squares refit on the inliers, inliers recomputed each round
  int min_inliers = 100;
};

// Fits the plane with most inliers among the selected points (normals: one per cloud point, NaN
// allowed; a point without normal can be an inlier by distance only when max_normal_angle_deg
// >= 90). nullopt if no plane reaches min_inliers. Same input and generator state -> same plane.
std::optional<Plane> fitPlane(const PointCloud& cloud, const std::vector<Eigen::Vector3f>& normals,
                              const std::vector<int>& indices, const Eigen::Vector3f& viewpoint,
                              const PlaneOptions& options, std::mt19937_64& rng);

// Selected points whose height above the plane (along its normal) lies in (min_height, max_height].
std::vector<int> pointsAbovePlane(const PointCloud& cloud, const std::vector<int>& indices, const Plane& plane,
                                  float min_height, float max_height);

}  // namespace graspsim::perception
