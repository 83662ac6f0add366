#include "perception/cylinder.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "perception/outline.h"

namespace graspsim::perception {
namespace {

// Infinite cylinder: axis through `point` along unit `axis`.
struct Model {
  Eigen::Vector3f point;
  Eigen::Vector3f axis;
  float radius;
};

// Axis and radius from two surface points and their normals: the axis is perpendicular to both
// normals, and passes through the closest approach of the two normal lines.
bool modelFromSample(const Eigen::Vector3f& p1, const Eigen::Vector3f& n1, const Eigen::Vector3f& p2,
                     const Eigen::Vector3f& n2, Model& model) {
  const Eigen::Vector3f axis = n1.cross(n2);
  const float sin_angle = axis.norm();
  if (!(sin_angle > 1e-3f)) return false;  // parallel normals: axis undetermined
  const Eigen::Vector3f w = p1 - p2;
  const float b = n1.dot(n2), d = n1.dot(w), e = n2.dot(w);
  const float denominator = 1 - b * b;  // normals are unit
  const float s = (b * e - d) / denominator, t = (e - b * d) / denominator;
  model.point = 0.5f * ((p1 + s * n1) + (p2 + t * n2));
  model.axis = axis / sin_angle;
  model.radius = ((p1 - model.point) - (p1 - model.point).dot(model.axis) * model.axis).norm();
  return std::isfinite(model.radius);
}

struct InlierTest {
  float weight, threshold;
  float max_point_distance;  // threshold / (1 - weight): beyond it no angle can make an inlier
  // PCL's normal-distance; the cheap point distance is checked first to skip the acos.
  bool accepts(const Model& m, const Eigen::Vector3f& p, const Eigen::Vector3f& n) const {
    const Eigen::Vector3f offset = p - m.point;
    const Eigen::Vector3f radial = offset - offset.dot(m.axis) * m.axis;
    const float r = radial.norm();
    const float point_distance = std::abs(r - m.radius);
    if (point_distance > max_point_distance || !(r > 0)) return false;
    const float cos_angle = std::min(1.0f, std::abs(n.dot(radial)) / r);
    return weight * std::acos(cos_angle) + (1 - weight) * point_distance <= threshold;
  }
};

bool withinLimits(const Model& m, const CylinderOptions& options, float min_axis_cos) {
  if (m.radius < options.min_radius || m.radius > options.max_radius) return false;
  return !options.axis_direction || std::abs(m.axis.dot(*options.axis_direction)) >= min_axis_cos;
}

std::vector<int> collectInliers(const PointCloud& cloud, const std::vector<Eigen::Vector3f>& normals,
                                const std::vector<int>& indices, const Model& m, const InlierTest& test) {
  std::vector<int> inliers;
  for (int i : indices) {
    if (test.accepts(m, cloud.points[size_t(i)], normals[size_t(i)])) inliers.push_back(i);
  }
  return inliers;
}

// Sum of squared point-to-surface distances.
double cost(const PointCloud& cloud, const std::vector<int>& inliers, const Eigen::Vector3d& point,
            const Eigen::Vector3d& axis, double radius) {
  double sum = 0;
  for (int i : inliers) {
    const Eigen::Vector3d w = cloud.points[size_t(i)].cast<double>() - point;
    const double e = (w - w.dot(axis) * axis).norm() - radius;
    sum += e * e;
  }
  return sum;
}

// Levenberg-Marquardt on the point-to-surface distances. Parameters are a local update
// (alpha, beta) of the axis along two perpendiculars u, v, (gamma, delta) of the axis point
// along u, v, and the radius change: 5 unknowns, no gauge freedom along the axis.
Model refine(const PointCloud& cloud, const std::vector<int>& inliers, const Model& start) {
  Eigen::Vector3d axis = start.axis.cast<double>().normalized();
  Eigen::Vector3d point = start.point.cast<double>();
  double radius = start.radius;
  double lambda = 1e-3;
  double current = cost(cloud, inliers, point, axis, radius);
  for (int iteration = 0; iteration < 20; ++iteration) {
    const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
    Eigen::Matrix<double, 5, 5> JtJ = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 1> Jte = Eigen::Matrix<double, 5, 1>::Zero();
    for (int i : inliers) {
      const Eigen::Vector3d w = cloud.points[size_t(i)].cast<double>() - point;
      const Eigen::Vector3d radial = w - w.dot(axis) * axis;
      const double distance = radial.norm();
      if (distance < 1e-12) continue;
      const Eigen::Vector3d r_hat = radial / distance;
      const double along = w.dot(axis);
      Eigen::Matrix<double, 5, 1> J;
      J << -along * r_hat.dot(u), -along * r_hat.dot(v), -r_hat.dot(u), -r_hat.dot(v), -1.0;
      JtJ.noalias() += J * J.transpose();
      Jte.noalias() += J * (distance - radius);
    }
    Eigen::Matrix<double, 5, 5> damped = JtJ;
    damped.diagonal() *= 1 + lambda;
    const Eigen::Matrix<double, 5, 1> step = damped.ldlt().solve(-Jte);
    const Eigen::Vector3d new_axis = (axis + step[0] * u + step[1] * v).normalized();
    const Eigen::Vector3d new_point = point + step[2] * u + step[3] * v;
    const double new_radius = radius + step[4];
    const double candidate = cost(cloud, inliers, new_point, new_axis, new_radius);
    if (candidate < current) {
      const bool converged = current - candidate < 1e-10 * current;
      axis = new_axis, point = new_point, radius = new_radius, current = candidate;
      lambda = std::max(1e-9, lambda * 0.1);
      if (converged) break;
    } else {
      lambda *= 10;
      if (lambda > 1e6) break;
    }
  }
  return {point.cast<float>(), axis.cast<float>(), float(radius)};
}

// Fraction of 36 sectors around the axis holding at least a quarter of the mean sector count.
float angularCoverage(const PointCloud& cloud, const std::vector<int>& inliers, const Model& m) {
  constexpr int kSectors = 36;
  int counts[kSectors] = {};
  const Eigen::Vector3f u = m.axis.unitOrthogonal(), v = m.axis.cross(u);
  for (int i : inliers) {
    const Eigen::Vector3f w = cloud.points[size_t(i)] - m.point;
    const float angle = std::atan2(w.dot(v), w.dot(u));  // (-pi, pi]
    counts[std::clamp(int((angle + float(std::numbers::pi)) / float(2 * std::numbers::pi) * kSectors), 0,
                      kSectors - 1)]++;
  }
  const float needed = 0.25f * float(inliers.size()) / kSectors;
  int covered = 0;
  for (int c : counts) covered += c > 0 && float(c) >= needed;
  return float(covered) / kSectors;
}

// Extent along the axis of the selected points near the fitted surface. Point distance alone
// decides here: near the rim and the table the normals blend neighbouring surfaces, so the
// normal-tested inliers stop short of the true ends.
std::pair<float, float> axialExtent(const PointCloud& cloud, const std::vector<int>& indices, const Model& m,
                                    float tolerance) {
  float lo = INFINITY, hi = -INFINITY;
  for (int i : indices) {
    const Eigen::Vector3f w = cloud.points[size_t(i)] - m.point;
    const float along = w.dot(m.axis);
    if (std::abs((w - along * m.axis).norm() - m.radius) > tolerance) continue;
    lo = std::min(lo, along);
    hi = std::max(hi, along);
  }
  return {lo, hi};
}

float rmsDistance(const PointCloud& cloud, const std::vector<int>& inliers, const Model& m) {
  double sq_sum = 0;
  for (int i : inliers) {
    const Eigen::Vector3f w = cloud.points[size_t(i)] - m.point;
    const double e = (w - w.dot(m.axis) * m.axis).norm() - m.radius;
    sq_sum += e * e;
  }
  return float(std::sqrt(sq_sum / double(inliers.size())));
}

Cylinder describe(const PointCloud& cloud, const std::vector<int>& selected, std::vector<int> inliers, Model m,
                  const CylinderOptions& options) {
  const Eigen::Vector3f toward = options.axis_direction ? *options.axis_direction : options.viewpoint - m.point;
  if (m.axis.dot(toward) < 0) m.axis = -m.axis;
  Cylinder c;
  c.axis = m.axis;
  c.radius = m.radius;
  c.rms = rmsDistance(cloud, inliers, m);
  const auto [lo, hi] = axialExtent(cloud, selected, m, std::max(3 * c.rms, 0.002f));
  c.center = m.point + 0.5f * (lo + hi) * m.axis;
  c.height = hi - lo;
  c.coverage = angularCoverage(cloud, inliers, m);
  const float support = float(inliers.size()) / float(selected.size());
  const float coverage_factor = std::min(1.0f, c.coverage / options.full_coverage);
  const float quality = std::clamp(1 - c.rms / options.distance_threshold, 0.0f, 1.0f);
  c.confidence = std::clamp(support * coverage_factor * quality, 0.0f, 1.0f);
  c.inliers = std::move(inliers);
  return c;
}

}  // namespace

std::optional<Cylinder> fitCylinder(const PointCloud& cloud, const std::vector<Eigen::Vector3f>& normals,
                                    const std::vector<int>& indices, const CylinderOptions& options,
                                    std::mt19937_64& rng) {
  std::vector<int> with_normal;
  for (int i : indices) {
    if (isFinite(normals[size_t(i)])) with_normal.push_back(i);
  }
  if (with_normal.size() < 2) return std::nullopt;
  const float w = options.normal_distance_weight;
  const InlierTest test{w, options.distance_threshold, options.distance_threshold / std::max(1e-6f, 1 - w)};
  const float min_axis_cos = std::cos(options.max_axis_angle_deg * float(std::numbers::pi / 180));

  const size_t sample_size = std::min(with_normal.size(), size_t(std::max(1, options.score_sample_size)));
  std::vector<Eigen::Vector3f> sample_points(sample_size), sample_normals(sample_size);
  for (size_t s = 0; s < sample_size; ++s) {
    const size_t i = size_t(sample_size == with_normal.size() ? with_normal[s] : with_normal[rng() % with_normal.size()]);
    sample_points[s] = cloud.points[i];
    sample_normals[s] = normals[i];
  }

  Model best{};
  size_t best_count = 0;
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    const size_t i1 = size_t(with_normal[rng() % with_normal.size()]);
    const size_t i2 = size_t(with_normal[rng() % with_normal.size()]);
    Model m{};
    if (i1 == i2 || !modelFromSample(cloud.points[i1], normals[i1], cloud.points[i2], normals[i2], m)) continue;
    if (!withinLimits(m, options, min_axis_cos)) continue;
    size_t count = 0;
    for (size_t s = 0; s < sample_size; ++s) count += test.accepts(m, sample_points[s], sample_normals[s]);
    if (count > best_count) {
      best_count = count;
      best = m;
    }
  }
  if (best_count == 0) return std::nullopt;

  std::vector<int> inliers = collectInliers(cloud, normals, with_normal, best, test);
  for (int round = 0; round < options.refine_rounds && int(inliers.size()) >= options.min_inliers; ++round) {
    best = refine(cloud, inliers, best);
    inliers = collectInliers(cloud, normals, with_normal, best, test);
  }
  if (int(inliers.size()) < options.min_inliers || !withinLimits(best, options, min_axis_cos)) return std::nullopt;
  return describe(cloud, indices, std::move(inliers), best, options);
}

std::optional<Cylinder> cylinderFromTop(const Plane& top, const std::vector<Eigen::Vector3f>& outline,
                                        const Plane& table) {
  const Eigen::Vector3f up = table.normal;
  const Eigen::Vector3f u = up.unitOrthogonal(), v = up.cross(u);
  std::vector<Eigen::Vector2f> flat;
  for (const Eigen::Vector3f& p : outline) flat.emplace_back(p.dot(u), p.dot(v));
  const std::optional<Circle> circle = fitCircle(flat);
  if (!circle || top.inliers.empty()) return std::nullopt;
  const float pitch = std::sqrt(std::abs(polygonArea(flat)) / float(top.inliers.size()));
  const float height = table.signedDistance(-top.d * top.normal);
  if (!(height > 0)) return std::nullopt;
  Cylinder c;
  c.axis = up;
  c.radius = circle->radius + 0.25f * pitch;
  c.height = height;
  c.center = circle->center.x() * u + circle->center.y() * v + (0.5f * height - table.d) * up;
  return c;
}

float signedDistance(const Cylinder& c, const Eigen::Vector3f& p) {
  const Eigen::Vector3f w = p - c.center;
  const float along = w.dot(c.axis);
  const Eigen::Vector2f q((w - along * c.axis).norm() - c.radius, std::abs(along) - 0.5f * c.height);
  const float outside = q.cwiseMax(0.0f).norm();
  return outside > 0 ? outside : q.maxCoeff();
}

}  // namespace graspsim::perception
