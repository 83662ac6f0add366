#include "perception/pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "perception/filters.h"
#include "perception/outline.h"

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

std::string mm(float metres) { return std::to_string(int(std::lround(metres * 1000))) + " mm"; }

// The side-fitted cylinder of a cluster, when it passes the confidence and standing tests
// (else nullopt, and the reason in `why`).
std::optional<Cylinder> sideCylinder(const PointCloud& cloud, const std::vector<Eigen::Vector3f>& normals,
                                     const std::vector<int>& cluster, const Plane& table,
                                     const PipelineOptions& options, std::mt19937_64& rng, std::string& why) {
  CylinderOptions cylinder_options = options.cylinder;
  cylinder_options.viewpoint = options.viewpoint;
  if (options.upright_only) cylinder_options.axis_direction = table.normal;
  std::optional<Cylinder> fit = fitCylinder(cloud, normals, cluster, cylinder_options, rng);
  if (!fit) {
    why = "no cylinder within the radius and axis limits";
    return std::nullopt;
  }
  if (fit->confidence < options.min_confidence) {
    why = "cylinder confidence " + std::to_string(fit->confidence) + " below " + std::to_string(options.min_confidence);
    return std::nullopt;
  }
  // Upright objects stand on the table; a fit ending higher up is something else (a robot link
  // reaching into the working volume, an object's handle).
  const float gap = bottomGap(*fit, table);
  if (options.upright_only && gap > options.snap_to_table) {
    why = "cylinder bottom " + mm(gap) + " above the table: not standing on it";
    return std::nullopt;
  }
  snapBottomToTable(*fit, table, options.snap_to_table);
  return fit;
}

// Fraction of the cluster within the tolerance of the model's surface.
float explainedFraction(const PointCloud& cloud, const std::vector<int>& cluster, const Detection& model,
                        float tolerance) {
  size_t n = 0;
  for (int i : cluster) n += std::abs(model.signedDistance(cloud.points[size_t(i)])) <= tolerance;
  return cluster.empty() ? 0.0f : float(n) / float(cluster.size());
}

// RMS distance of the top face's outline to the model's footprint boundary (0 without a top).
float outlineRms(const std::vector<Eigen::Vector3f>& outline, const Detection& d) {
  double sq = 0;
  for (const Eigen::Vector3f& p : outline) {
    float e;
    if (d.shape == Shape::kBox) {
      e = footprintDistance(d.box, p);
    } else {
      const Eigen::Vector3f w = p - d.cylinder.center;
      e = (w - w.dot(d.cylinder.axis) * d.cylinder.axis).norm() - d.cylinder.radius;
    }
    sq += double(e) * e;
  }
  return outline.empty() ? 0.0f : float(std::sqrt(sq / double(outline.size())));
}

// Table points inside the model's footprint shrunk by 5 mm: none when it stands there.
int tableSeenUnder(const PointCloud& cloud, const Plane& table, const Detection& d) {
  constexpr float kMargin = 0.005f;
  int seen = 0;
  for (int i : table.inliers) {
    const Eigen::Vector3f& p = cloud.points[size_t(i)];
    if (d.shape == Shape::kBox) {
      const Eigen::Vector3f q = d.box.axes.transpose() * (p - d.box.center);
      seen += std::abs(q.x()) < 0.5f * d.box.size.x() - kMargin && std::abs(q.y()) < 0.5f * d.box.size.y() - kMargin;
    } else {
      const Eigen::Vector3f w = p - d.cylinder.center;
      seen += (w - w.dot(d.cylinder.axis) * d.cylinder.axis).norm() < d.cylinder.radius - kMargin;
    }
  }
  return seen;
}

// Table points inside the cluster's own outline (its convex hull on the table, shrunk by 5 mm):
// for the fallback, whose bounding box has corners beside a round object.
int tableSeenUnderCluster(const PointCloud& cloud, const Plane& table, const std::vector<int>& cluster) {
  constexpr float kMargin = 0.005f;
  const Eigen::Vector3f u = table.normal.unitOrthogonal(), v = table.normal.cross(u);
  const auto flat = [&](const Eigen::Vector3f& p) { return Eigen::Vector2f(p.dot(u), p.dot(v)); };
  std::vector<Eigen::Vector2f> projected;
  projected.reserve(cluster.size());
  for (int i : cluster) projected.push_back(flat(cloud.points[size_t(i)]));
  const std::vector<Eigen::Vector2f> hull = convexHull(std::move(projected));
  int seen = 0;
  for (int i : table.inliers) seen += insideConvex(hull, flat(cloud.points[size_t(i)]), kMargin);
  return seen;
}

float lowestHeight(const PointCloud& cloud, const std::vector<int>& cluster, const Plane& table) {
  float lowest = INFINITY;
  for (int i : cluster) lowest = std::min(lowest, table.signedDistance(cloud.points[size_t(i)]));
  return lowest;
}

// Every model that might explain cluster k, scored; the best one becomes its detection. A side
// fit (the most surface evidence) is replaced only by a clearly better model.
void detectObject(const PointCloud& cloud, const std::vector<Eigen::Vector3f>& normals, size_t k,
                  const PipelineOptions& options, std::mt19937_64& rng, PerceptionResult& result) {
  constexpr float kClearlyBetter = 0.03f;
  constexpr int kMaxTableUnder = 20;  // table points seen inside a footprint (noise, mixed pixels)
  const std::vector<int>& cluster = result.clusters[k];
  const Plane& table = *result.plane;
  const float tolerance = options.boxes.surface_tolerance;
  std::vector<std::string> why;

  std::vector<Detection> candidates;
  std::string reason;
  if (std::optional<Cylinder> side = sideCylinder(cloud, normals, cluster, table, options, rng, reason)) {
    candidates.push_back(Detection::of(std::move(*side), "side fit"));
  } else {
    why.push_back(reason);
  }
  const Faces faces = findFaces(cloud, normals, cluster, table, options.boxes, rng);
  std::vector<Eigen::Vector3f> outline;
  if (faces.top) outline = outlineOf(cloud, *faces.top);
  if (std::optional<Box> box = boxFromFaces(cloud, cluster, faces, table, options.boxes, reason)) {
    candidates.push_back(Detection::of(std::move(*box), "faces"));
  } else {
    why.push_back("no box: " + reason);
  }
  // The lid only stands in for a side fit (seen from above, the side is a thin ring).
  if (faces.top && (candidates.empty() || candidates.front().shape != Shape::kCylinder)) {
    std::optional<Cylinder> lid = cylinderFromTop(*faces.top, outline, table);
    if (lid && lid->radius >= options.cylinder.min_radius && lid->radius <= options.cylinder.max_radius) {
      explainByDistance(cloud, cluster, tolerance, *lid);
      candidates.push_back(Detection::of(std::move(*lid), "top disc"));
    }
  }
  // Models built from the table up stand on it by construction; what says they do not is the
  // table seen where they stand (a link or a handle above it, seen from the side). A side fit is
  // judged by its own bottom.
  const bool reaches_down =
      lowestHeight(cloud, cluster, table) <= options.min_height_above_plane + options.snap_to_table;
  const auto stands = [&](const Detection& d) {
    if (reaches_down || !options.upright_only || d.model == "side fit") return true;
    const int seen = tableSeenUnder(cloud, table, d);
    if (seen <= kMaxTableUnder) return true;
    why.push_back(std::string(toString(d.shape)) + " (" + d.model + "): the table is seen under it (" +
                  std::to_string(seen) + " points): not standing on it");
    return false;
  };
  std::erase_if(candidates, [&](const Detection& d) { return !stands(d); });
  int best = -1;
  float best_score = -INFINITY;
  for (size_t c = 0; c < candidates.size(); ++c) {
    Detection& d = candidates[c];
    d.cluster = int(k);
    d.explained = explainedFraction(cloud, cluster, d, tolerance);
    const float score = d.explained - options.outline_weight * outlineRms(outline, d);
    const float margin = best >= 0 && candidates[size_t(best)].model == "side fit" ? kClearlyBetter : 0.0f;
    if (best < 0 || score > best_score + margin) best = int(c), best_score = score;
  }
  if (best >= 0 && candidates[size_t(best)].explained >= options.min_explained) {
    Detection& d = candidates[size_t(best)];
    result.notes.push_back(note(k, std::string(toString(d.shape)) + " (" + d.model + "), explains " +
                                       std::to_string(int(std::lround(100 * d.explained))) + "% of its points"));
    result.detections.push_back(std::move(d));
    return;
  }
  if (best >= 0) {
    const Detection& d = candidates[size_t(best)];
    why.push_back("the best model, " + std::string(toString(d.shape)) + " (" + d.model + "), explains only " +
                  std::to_string(int(std::lround(100 * d.explained))) + "% of its points");
  }
  // The fallback, bounds from the table up, needs the cluster to stand on the table: to reach it,
  // or to hide it from a camera above (seen from above, an object shows only its upper part). A
  // shape no model explains above the table otherwise is more likely an arm or a hand, or beyond
  // the table's edge, than an object.
  std::string all;
  for (const std::string& w : why) all += (all.empty() ? "" : "; ") + w;
  if (!options.fallback) {
    result.notes.push_back(note(k, all));
    return;
  }
  if (!reaches_down && options.upright_only) {
    // Hidden by the object, not beyond the table's edge: only a camera looking down steeply
    // (60 degrees or more) hides the table under what it sees.
    constexpr float kMinElevationDeg = 60.0f;
    Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
    for (int i : cluster) centroid += cloud.points[size_t(i)] / float(cluster.size());
    const Eigen::Vector3f to_eye = (options.viewpoint - centroid).normalized();
    const float elevation =
        std::asin(std::clamp(to_eye.dot(table.normal), -1.0f, 1.0f)) * 180.0f / float(std::numbers::pi);
    const int seen = elevation >= kMinElevationDeg ? tableSeenUnderCluster(cloud, table, cluster) : -1;
    if (seen < 0 || seen > kMaxTableUnder) {
      result.notes.push_back(note(k, all + "; no fallback: it ends above the table" +
                                         (seen < 0 ? std::string(", seen from the side")
                                                   : ", which is seen under it (" + std::to_string(seen) + " points)")));
      return;
    }
  }
  Detection fallback = Detection::of(principalAxesBox(cloud, cluster, table), "principal axes");
  fallback.cluster = int(k);
  result.notes.push_back(note(k, "unknown shape, its principal-axes bounds (" + all + ")"));
  result.detections.push_back(std::move(fallback));
}

}  // namespace

namespace {

// The pipeline from the plane on; the timer runs since the crop.
PerceptionResult fromPlane(const PointCloud& cloud, const std::vector<int>& selected,
                           const std::vector<Eigen::Vector3f>& normals, const PipelineOptions& options,
                           std::mt19937_64& rng, PerceptionResult result, Stopwatch& total, Stopwatch& step,
                           bool grasps = true) {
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
  for (size_t k = 0; k < result.clusters.size(); ++k) detectObject(cloud, normals, k, options, rng, result);
  result.timings.objects = step.lap();
  if (!grasps) {
    result.timings.total = total.lap();
    return result;
  }
  for (size_t d = 0; d < result.detections.size(); ++d) {
    const Detection& object = result.detections[d];
    addGrasps(cloud, object, int(d), result.clusters[size_t(object.cluster)], options.viewpoint, options.grasps,
              result.grasps);
  }
  sortCandidates(result.grasps);
  result.timings.grasps = step.lap();
  result.timings.total = total.lap();
  return result;
}

}  // namespace

PerceptionResult runPipeline(const PointCloud& cloud, const PipelineOptions& options, std::mt19937_64& rng) {
  PerceptionResult result;
  Stopwatch total, step;
  const std::vector<int> selected = cropBox(cloud, options.crop);
  result.timings.crop = step.lap();
  const std::vector<Eigen::Vector3f> normals = estimateNormals(cloud, selected, options.viewpoint, options.normals);
  result.timings.normals = step.lap();
  return fromPlane(cloud, selected, normals, options, rng, std::move(result), total, step);
}

PerceptionResult detectObjects(const PointCloud& cloud, const std::vector<Eigen::Vector3f>& normals,
                               const PipelineOptions& options, std::mt19937_64& rng) {
  PerceptionResult result;
  Stopwatch total, step;
  const std::vector<int> selected = cropBox(cloud, options.crop);
  result.timings.crop = step.lap();
  return fromPlane(cloud, selected, normals, options, rng, std::move(result), total, step, false);
}

}  // namespace graspsim::perception
