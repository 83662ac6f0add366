#include "perception/pipeline.h"

#include <chrono>

#include "perception/filters.h"

namespace graspsim::perception {
namespace {

class Stopwatch {
 public:
  // Milliseconds since construction or the previous lap.
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// Distance along the axis from the table up to the cylinder's bottom (negative below it).
float bottomGap(const Cylinder& c, const Plane& plane) {
  const float along = c.axis.dot(plane.normal);
  const Eigen::Vector3f bottom = c.center - 0.5f * c.height * c.axis;
  return plane.signedDistance(bottom) / along;
}

// Moves the bottom of a standing cylinder down to the table when the cut-off left it just above.
void snapBottomToTable(Cylinder& c, const Plane& plane, float max_gap) {
  if (c.axis.dot(plane.normal) < 0.5f) return;  // not standing on this plane
  const float gap = bottomGap(c, plane);
  if (gap <= 0 || gap > max_gap) return;
  c.height += gap;
  c.center -= 0.5f * gap * c.axis;
}

std::string note(size_t cluster, const std::string& what) { return "cluster " + std::to_string(cluster) + ": " + what; }

void fitCylinders(const PointCloud& cloud, const std::vector<Eigen::Vector3f>& normals, const PipelineOptions& options,
                  std::mt19937_64& rng, PerceptionResult& result) {
  CylinderOptions cylinder_options = options.cylinder;
  cylinder_options.viewpoint = options.viewpoint;
  if (options.upright_only) cylinder_options.axis_direction = result.plane->normal;
  for (size_t k = 0; k < result.clusters.size(); ++k) {
    std::optional<Cylinder> fit = fitCylinder(cloud, normals, result.clusters[k], cylinder_options, rng);
    if (!fit) {
      result.notes.push_back(note(k, "no cylinder within the radius and axis limits"));
      continue;
    }
    if (fit->confidence < options.min_confidence) {
      result.notes.push_back(note(k, "cylinder confidence " + std::to_string(fit->confidence) + " below " +
                                         std::to_string(options.min_confidence)));
      continue;
    }
    // Upright objects stand on the table; a fit ending higher up is something else (a robot link
    // reaching into the working volume, an object's handle).
    const float gap = bottomGap(*fit, *result.plane);
    if (options.upright_only && gap > options.snap_to_table) {
      result.notes.push_back(note(k, "cylinder bottom " + std::to_string(gap) + " m above the table: not standing on it"));
      continue;
    }
    snapBottomToTable(*fit, *result.plane, options.snap_to_table);
    result.cylinders.push_back(std::move(*fit));
    result.cylinder_cluster.push_back(int(k));
  }
}

}  // namespace

PerceptionResult runPipeline(const PointCloud& cloud, const PipelineOptions& options, std::mt19937_64& rng) {
  PerceptionResult result;
  Stopwatch total, step;
  const std::vector<int> selected = cropBox(cloud, options.crop);
  result.timings.crop = step.lap();
  const std::vector<Eigen::Vector3f> normals = estimateNormals(cloud, selected, options.viewpoint, options.normals);
  result.timings.normals = step.lap();
  result.plane = fitPlane(cloud, normals, selected, options.viewpoint, options.plane, rng);
  result.timings.plane = step.lap();
  if (!result.plane) {
    result.notes.push_back("no table plane");
    result.timings.total = total.lap();
    return result;
  }
  const std::vector<int> above = pointsAbovePlane(cloud, selected, *result.plane, options.min_height_above_plane,
                                                  options.max_height_above_plane);
  result.clusters = euclideanClusters(cloud, above, options.clusters);
  result.timings.clusters = step.lap();
  fitCylinders(cloud, normals, options, rng, result);
  result.timings.cylinders = step.lap();
  for (size_t c = 0; c < result.cylinders.size(); ++c) {
    addCylinderGrasps(cloud, result.cylinders[c], int(c), result.clusters[size_t(result.cylinder_cluster[c])],
                      options.viewpoint, options.grasps, result.grasps);
  }
  sortCandidates(result.grasps);
  result.timings.grasps = step.lap();
  result.timings.total = total.lap();
  return result;
}

}  // namespace graspsim::perception
