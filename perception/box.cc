#include "perception/box.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>

#include "perception/outline.h"

namespace graspsim::perception {
namespace {

// The q and 1 - q quantiles of the values (q small): the extent without a stray point's reach.
std::pair<float, float> trimmedRange(std::vector<float> values, float q) {
  const size_t lo = size_t(q * float(values.size() - 1));
  const size_t hi = values.size() - 1 - lo;
  std::nth_element(values.begin(), values.begin() + long(lo), values.end());
  const float low = values[lo];
  std::nth_element(values.begin(), values.begin() + long(hi), values.end());
  return {low, values[hi]};
}

// x and y in the table plane from a horizontal direction; z is up.
Eigen::Matrix3f frameFrom(const Eigen::Vector3f& up, const Eigen::Vector3f& horizontal) {
  Eigen::Matrix3f R;
  R.col(2) = up;
  R.col(0) = (horizontal - horizontal.dot(up) * up).normalized();
  R.col(1) = up.cross(R.col(0));
  return R;
}

// The point with coordinates (x along axes x, y along axes y, height above the table); axes z is
// the table normal.
Eigen::Vector3f pointAt(const Eigen::Matrix3f& axes, const Plane& table, const Eigen::Vector3f& xyh) {
  return xyh.x() * axes.col(0) + xyh.y() * axes.col(1) + (xyh.z() - table.d) * axes.col(2);
}

// In-plane coordinates of 3D points along two unit directions.
std::vector<Eigen::Vector2f> project(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& u,
                                     const Eigen::Vector3f& v) {
  std::vector<Eigen::Vector2f> out;
  out.reserve(points.size());
  for (const Eigen::Vector3f& p : points) out.emplace_back(p.dot(u), p.dot(v));
  return out;
}

// The box's extent along an axis from the face inliers' coordinates, widened by a quarter of
// the sampling pitch on each side: the outermost samples lie about that far inside the edges
// (cylinderFromTop says how it was measured).
std::pair<float, float> extent(const std::vector<float>& along, float pitch) {
  auto [lo, hi] = trimmedRange(along, 0.005f);
  return {lo - 0.25f * pitch, hi + 0.25f * pitch};
}

}  // namespace

Faces findFaces(const PointCloud& cloud, const std::vector<Eigen::Vector3f>& normals, const std::vector<int>& cluster,
                const Plane& table, const BoxOptions& options, std::mt19937_64& rng) {
  Faces faces;
  const float tilt = options.max_tilt_deg * float(std::numbers::pi / 180);
  const size_t min_points = std::max(size_t(options.face.min_inliers),
                                     size_t(options.min_face_fraction * float(cluster.size())));
  std::vector<int> remaining = cluster;
  // The viewpoint only orients the normal; faces are re-oriented against the table below.
  const Eigen::Vector3f above = -table.d * table.normal + table.normal;
  for (int k = 0; k < options.max_faces && remaining.size() >= min_points; ++k) {
    std::optional<Plane> face = fitPlane(cloud, normals, remaining, above, options.face, rng);
    if (!face || face->inliers.size() < min_points) break;
    // Both ascending (inliers are collected in the order of `remaining`).
    std::vector<int> rest;
    std::set_difference(remaining.begin(), remaining.end(), face->inliers.begin(), face->inliers.end(),
                        std::back_inserter(rest));
    remaining = std::move(rest);
    const float cos_up = std::abs(face->normal.dot(table.normal));
    if (cos_up >= std::cos(tilt)) {
      if (face->normal.dot(table.normal) < 0) face->normal = -face->normal, face->d = -face->d;
      const float height = table.signedDistance(-face->d * face->normal);
      const float top_height = faces.top ? table.signedDistance(-faces.top->d * faces.top->normal) : -INFINITY;
      if (height > top_height) faces.top = std::move(face);
    } else if (cos_up <= std::sin(tilt)) {
      faces.sides.push_back(std::move(*face));
    }
  }
  return faces;
}

std::vector<Eigen::Vector3f> outlineOf(const PointCloud& cloud, const Plane& face) {
  const Eigen::Vector3f u = face.normal.unitOrthogonal(), v = face.normal.cross(u);
  std::vector<Eigen::Vector2f> flat;
  flat.reserve(face.inliers.size());
  for (int i : face.inliers) flat.emplace_back(cloud.points[size_t(i)].dot(u), cloud.points[size_t(i)].dot(v));
  std::vector<Eigen::Vector3f> outline;
  for (const Eigen::Vector2f& q : convexHull(std::move(flat))) outline.push_back(q.x() * u + q.y() * v - face.d * face.normal);
  return outline;
}

std::optional<Box> boxFromFaces(const PointCloud& cloud, const std::vector<int>& cluster, const Faces& faces,
                                const Plane& table, const BoxOptions& options, std::string& why) {
  const Eigen::Vector3f up = table.normal;
  if (!faces.top && faces.sides.empty()) {
    why = "no planar face";
    return std::nullopt;
  }
  Box box;
  box.side_faces = int(faces.sides.size());
  box.top_face = faces.top.has_value();
  // Sampling pitch: the spacing of the best-sampled face's points (area per point).
  float pitch = 0;
  const Plane& densest = faces.top ? *faces.top : faces.sides.front();
  const std::vector<Eigen::Vector3f> outline = outlineOf(cloud, densest);
  if (outline.size() >= 3) {
    const Eigen::Vector3f u = densest.normal.unitOrthogonal(), v = densest.normal.cross(u);
    pitch = std::sqrt(std::abs(polygonArea(project(outline, u, v))) / float(densest.inliers.size()));
  }
  if (!faces.sides.empty()) {
    box.axes = frameFrom(up, faces.sides.front().normal);
  } else {
    const Eigen::Vector3f u = up.unitOrthogonal(), v = up.cross(u);
    const std::optional<Rectangle> r = minAreaRectangle(convexHull(project(outline, u, v)));
    if (!r) {
      why = "top face too small for an outline";
      return std::nullopt;
    }
    const Eigen::Vector2f longer = r->size.x() >= r->size.y() ? r->axis : Eigen::Vector2f(-r->axis.y(), r->axis.x());
    box.axes = frameFrom(up, longer.x() * u + longer.y() * v);
  }
  std::vector<float> xs, ys, heights;
  auto add = [&](const Plane& face) {
    for (int i : face.inliers) {
      const Eigen::Vector3f& p = cloud.points[size_t(i)];
      xs.push_back(p.dot(box.axes.col(0)));
      ys.push_back(p.dot(box.axes.col(1)));
      heights.push_back(table.signedDistance(p));
    }
  };
  if (faces.top) add(*faces.top);
  for (const Plane& side : faces.sides) add(side);
  const auto [x_lo, x_hi] = extent(xs, pitch);
  const auto [y_lo, y_hi] = extent(ys, pitch);
  // Standing on the table: from it up to the top face, or to the highest side point.
  const float top = faces.top ? table.signedDistance(-faces.top->d * faces.top->normal)
                              : trimmedRange(heights, 0.005f).second + 0.25f * pitch;
  box.size = Eigen::Vector3f(x_hi - x_lo, y_hi - y_lo, top);
  if (box.size.minCoeff() < options.min_size) {
    why = "an extent under " + std::to_string(int(options.min_size * 1000)) + " mm was not observed (one face seen edge-on)";
    return std::nullopt;
  }
  box.center = pointAt(box.axes, table, {0.5f * (x_lo + x_hi), 0.5f * (y_lo + y_hi), 0.5f * top});
  explainByDistance(cloud, cluster, options.surface_tolerance, box);
  return box;
}

Box principalAxesBox(const PointCloud& cloud, const std::vector<int>& cluster, const Plane& table) {
  const Eigen::Vector3f up = table.normal;
  const Eigen::Vector3f u = up.unitOrthogonal(), v = up.cross(u);
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (int i : cluster) mean += Eigen::Vector2d(cloud.points[size_t(i)].dot(u), cloud.points[size_t(i)].dot(v));
  mean /= double(std::max<size_t>(1, cluster.size()));
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int i : cluster) {
    const Eigen::Vector2d d = Eigen::Vector2d(cloud.points[size_t(i)].dot(u), cloud.points[size_t(i)].dot(v)) - mean;
    cov += d * d.transpose();
  }
  const Eigen::Vector2f major = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov).eigenvectors().col(1).cast<float>();
  Box box;
  box.from_principal_axes = true;
  box.axes = frameFrom(up, major.x() * u + major.y() * v);
  Eigen::AlignedBox3f bounds;
  for (int i : cluster) {
    const Eigen::Vector3f& p = cloud.points[size_t(i)];
    bounds.extend(Eigen::Vector3f(p.dot(box.axes.col(0)), p.dot(box.axes.col(1)), table.signedDistance(p)));
  }
  bounds.min().z() = 0;
  box.size = bounds.sizes();
  box.center = pointAt(box.axes, table, bounds.center());
  box.inliers = cluster;
  return box;
}

float signedDistance(const Box& box, const Eigen::Vector3f& p) {
  const Eigen::Vector3f q = (box.axes.transpose() * (p - box.center)).cwiseAbs() - 0.5f * box.size;
  const float outside = q.cwiseMax(0.0f).norm();
  return outside > 0 ? outside : q.maxCoeff();
}

float footprintDistance(const Box& box, const Eigen::Vector3f& p) {
  const Eigen::Vector3f d = box.axes.transpose() * (p - box.center);
  const Eigen::Vector2f q(std::abs(d.x()) - 0.5f * box.size.x(), std::abs(d.y()) - 0.5f * box.size.y());
  const float outside = q.cwiseMax(0.0f).norm();
  return outside > 0 ? outside : -q.maxCoeff();
}

}  // namespace graspsim::perception
