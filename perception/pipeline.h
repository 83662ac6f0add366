// The perception pipeline: cloud -> table plane -> clusters above it -> one object per cluster
// (the model that explains it best: a cylinder fitted to its side or to its top disc, a box
// bounded by its faces, else the bounds along its principal axes) -> scored grasp candidates,
// with per-step timings.
#pragma once

#include <optional>
#include <random>
#include <string>
#include <vector>

#include "perception/box.h"
#include "perception/cloud.h"
#include "perception/clustering.h"
#include "perception/cylinder.h"
#include "perception/grasp.h"
#include "perception/normals.h"
#include "perception/plane.h"

namespace graspsim::perception {

struct PipelineOptions {
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();  // sensor origin in the cloud's frame
  // Working volume (cloud frame); the default is PCL's reference pass-through z in [0, 1.5] m.
  Eigen::AlignedBox3f crop{Eigen::Vector3f(-INFINITY, -INFINITY, 0.0f), Eigen::Vector3f(INFINITY, INFINITY, 1.5f)};
  NormalOptions normals;
  PlaneOptions plane;
  float min_height_above_plane = 0.015f;  // m: lower points are left to the table
  float max_height_above_plane = 0.5f;
  ClusterOptions clusters;
  CylinderOptions cylinder;    // axis_direction is set to the table normal for each fit
  BoxOptions boxes;            // faces, boxes, and the tolerance that scores every model
  // Objects stand on the table: cylinder axes are constrained to the table normal, and a fit
  // whose bottom ends more than snap_to_table above the table is dropped (with a note), as is a
  // cluster whose lowest point is that far above the cut (min_height_above_plane).
  bool upright_only = true;
  float min_confidence = 0.2f; // weaker cylinder fits are dropped (with a note)
  // The best model must explain this fraction of its cluster's points (within
  // boxes.surface_tolerance of its surface); otherwise the cluster gets the principal-axes
  // fallback (when allowed), whose grasps score lower.
  float min_explained = 0.6f;
  bool fallback = true;
  // A model's score is its explained fraction less this weight times the RMS distance (m) of the
  // top face's outline to the model's: what tells a box's lid from a can's seen from above.
  float outline_weight = 20.0f;
  // A standing object's bottom is on the table, but the points near the table were cut: extend
  // the extent down to the plane when the lowest surface point is this close above it.
  float snap_to_table = 0.03f;
  GraspOptions grasps;
};

struct PipelineTimings {  // wall-clock milliseconds per step
  double crop = 0, normals = 0, plane = 0, clusters = 0, objects = 0, grasps = 0, total = 0;
};

struct PerceptionResult {
  std::optional<Plane> plane;
  std::vector<std::vector<int>> clusters;  // cloud indices, largest first
  std::vector<Detection> detections;       // at most one per cluster, in cluster order
  GraspPlan grasps;                        // candidates of all detections, best first
  std::vector<std::string> notes;          // how each cluster was explained, or why not
  PipelineTimings timings;
};

// Same cloud, options and generator state -> same result (timings aside).
PerceptionResult runPipeline(const PointCloud& cloud, const PipelineOptions& options, std::mt19937_64& rng);

// The same up to the detections, without grasp candidates, and with the normals given (one per
// cloud point, NaN where unknown: for clouds fused from several sensors, each point's normal
// estimated in its own sensor's organized image and oriented toward it): the registry's
// "ransac" detector (a grasp generator proposes the target's grasps).
PerceptionResult detectObjects(const PointCloud& cloud, const std::vector<Eigen::Vector3f>& normals,
                               const PipelineOptions& options, std::mt19937_64& rng);

}  // namespace graspsim::perception
