// Upright boxes in a cluster, from the planar faces RANSAC finds in it, and the faces
// themselves (a standing object's top face is also what a camera above sees of a can).
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "perception/cloud.h"
#include "perception/plane.h"

namespace graspsim::perception {

struct Box {
  Eigen::Vector3f center = Eigen::Vector3f::Zero();  // middle of the box
  // Columns x, y, z: z is the table normal (up), x the normal of the best-seen side face (or
  // the top face's longer side when no side face was seen), y = z cross x.
  Eigen::Matrix3f axes = Eigen::Matrix3f::Identity();
  Eigen::Vector3f size = Eigen::Vector3f::Zero();  // full extents along the axes, m
  std::vector<int> inliers;  // cluster points within the surface tolerance of a face
  int side_faces = 0;        // vertical planes found (0 to 2 from one view)
  bool top_face = false;     // a horizontal plane found at the top
  float rms = 0;             // m, RMS point-to-surface distance of the inliers
  float confidence = 0;      // [0, 1]: explained fraction x fit quality
  // Not a box fit: the bounds of a shape no model explained, aligned with its principal axes
  // in the table plane.
  bool from_principal_axes = false;
};

// A cluster's planar faces, upright relative to the table.
struct Faces {
  std::optional<Plane> top;  // the highest horizontal face
  std::vector<Plane> sides;  // vertical faces, most inliers first
};

struct BoxOptions {
  // Tighter than the table's: a can's side is planar within 12 mm over a wide strip.
  PlaneOptions face{.iterations = 150, .distance_threshold = 0.004f, .max_normal_angle_deg = 15,
                    .score_sample_size = 2000, .refine_rounds = 3, .min_inliers = 40};
  int max_faces = 4;               // planes tried per cluster
  float min_face_fraction = 0.05f; // of the cluster's points; smaller planes are not faces
  float max_tilt_deg = 12;         // a face this close to vertical (side) or horizontal (top)
  float surface_tolerance = 0.006f;  // m: a point this close to the surface is explained
  float min_size = 0.01f;          // m: a smaller extent was not observed (one face seen edge-on)
};

// Up to max_faces planes of the cluster (normals: one per cloud point), each classified as the
// top or a side relative to the table; oblique planes are dropped. Same input and generator
// state -> same faces.
Faces findFaces(const PointCloud& cloud, const std::vector<Eigen::Vector3f>& normals, const std::vector<int>& cluster,
                const Plane& table, const BoxOptions& options, std::mt19937_64& rng);

// The upright box standing on the table that the faces bound. nullopt (with the reason in
// `why`) without a face, or when an extent was not observed.
std::optional<Box> boxFromFaces(const PointCloud& cloud, const std::vector<int>& cluster, const Faces& faces,
                                const Plane& table, const BoxOptions& options, std::string& why);

// The bounds of the cluster from the table up, aligned with its principal axes in the table
// plane: the fallback for a shape no model explained (from_principal_axes, confidence 0).
Box principalAxesBox(const PointCloud& cloud, const std::vector<int>& cluster, const Plane& table);

// Signed distance from p to the box's surface (its faces, the bottom included): negative inside.
float signedDistance(const Box& box, const Eigen::Vector3f& p);

// Fills a model's inliers (the cluster points within `tolerance` of its surface), rms and
// confidence (explained fraction x (1 - rms / tolerance)): how the models no RANSAC scored
// (boxes, lids) are judged on their cluster. Model: Box or Cylinder (its signedDistance).
template <typename Model>
void explainByDistance(const PointCloud& cloud, const std::vector<int>& cluster, float tolerance, Model& model) {
  model.inliers.clear();
  double sq = 0;
  for (int i : cluster) {
    const float d = std::abs(signedDistance(model, cloud.points[size_t(i)]));
    if (d > tolerance) continue;
    model.inliers.push_back(i);
    sq += double(d) * d;
  }
  model.rms = model.inliers.empty() ? 0.0f : float(std::sqrt(sq / double(model.inliers.size())));
  const float explained = cluster.empty() ? 0.0f : float(model.inliers.size()) / float(cluster.size());
  model.confidence = std::clamp(explained * (1 - model.rms / tolerance), 0.0f, 1.0f);
}

// Distance in the table plane from p to the boundary of the box's footprint.
float footprintDistance(const Box& box, const Eigen::Vector3f& p);

// The outline of a face: the convex hull of its inliers in its plane, as 3D points.
std::vector<Eigen::Vector3f> outlineOf(const PointCloud& cloud, const Plane& face);

}  // namespace graspsim::perception
