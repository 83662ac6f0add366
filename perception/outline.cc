#include "perception/outline.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace graspsim::perception {
namespace {

float cross(const Eigen::Vector2f& o, const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

std::vector<Eigen::Vector2f> convexHull(std::vector<Eigen::Vector2f> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2f> hull(2 * points.size());
  size_t k = 0;
  for (size_t i = 0; i < points.size(); ++i) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, lower = k + 1; i > 0; --i) {  // upper chain
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i - 1]) <= 0) --k;
    hull[k++] = points[i - 1];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

bool insideConvex(const std::vector<Eigen::Vector2f>& hull, const Eigen::Vector2f& p, float margin) {
  if (hull.size() < 3) return false;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2f& a = hull[i];
    const Eigen::Vector2f edge = hull[(i + 1) % hull.size()] - a;
    const Eigen::Vector2f w = p - a;
    // Distance to the left of the edge (inside for a counter-clockwise polygon).
    if (edge.x() * w.y() - edge.y() * w.x() < margin * edge.norm()) return false;
  }
  return true;
}

float polygonArea(const std::vector<Eigen::Vector2f>& polygon) {
  double twice = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2f& a = polygon[i];
    const Eigen::Vector2f& b = polygon[(i + 1) % polygon.size()];
    twice += double(a.x()) * b.y() - double(b.x()) * a.y();
  }
  return float(0.5 * twice);
}

std::optional<Rectangle> minAreaRectangle(const std::vector<Eigen::Vector2f>& hull) {
  if (hull.size() < 3) return std::nullopt;
  std::optional<Rectangle> best;
  float best_area = INFINITY;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2f edge = hull[(i + 1) % hull.size()] - hull[i];
    if (!(edge.norm() > 0)) continue;
    const Eigen::Vector2f u = edge.normalized(), v(-u.y(), u.x());
    float u_lo = INFINITY, u_hi = -INFINITY, v_lo = INFINITY, v_hi = -INFINITY;
    for (const Eigen::Vector2f& p : hull) {
      u_lo = std::min(u_lo, p.dot(u)), u_hi = std::max(u_hi, p.dot(u));
      v_lo = std::min(v_lo, p.dot(v)), v_hi = std::max(v_hi, p.dot(v));
    }
    const float area = (u_hi - u_lo) * (v_hi - v_lo);
    if (area < best_area) {
      best_area = area;
      best = Rectangle{0.5f * (u_lo + u_hi) * u + 0.5f * (v_lo + v_hi) * v, u, {u_hi - u_lo, v_hi - v_lo}};
    }
  }
  return best;
}

float distanceToBoundary(const Rectangle& r, const Eigen::Vector2f& p) {
  const Eigen::Vector2f d = p - r.center;
  const Eigen::Vector2f v(-r.axis.y(), r.axis.x());
  const Eigen::Vector2f q(std::abs(d.dot(r.axis)) - 0.5f * r.size.x(), std::abs(d.dot(v)) - 0.5f * r.size.y());
  const float outside = q.cwiseMax(0.0f).norm();
  return outside > 0 ? outside : -std::max(q.x(), q.y());
}

std::optional<Circle> fitCircle(const std::vector<Eigen::Vector2f>& points) {
  if (points.size() < 3) return std::nullopt;
  // x^2 + y^2 + D x + E y + F = 0, centred on the mean for conditioning.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2f& p : points) mean += p.cast<double>();
  mean /= double(points.size());
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
  Eigen::Vector3d Atb = Eigen::Vector3d::Zero();
  for (const Eigen::Vector2f& p : points) {
    const Eigen::Vector2d q = p.cast<double>() - mean;
    const Eigen::Vector3d a(q.x(), q.y(), 1.0);
    AtA += a * a.transpose();
    Atb -= a * q.squaredNorm();
  }
  Eigen::LDLT<Eigen::Matrix3d> ldlt(AtA);
  if (ldlt.info() != Eigen::Success || !(std::abs(ldlt.vectorD().minCoeff()) > 1e-12)) return std::nullopt;
  const Eigen::Vector3d s = ldlt.solve(Atb);
  const Eigen::Vector2d c(-s.x() / 2, -s.y() / 2);
  const double r2 = c.squaredNorm() - s.z();
  if (!(r2 > 0) || !c.allFinite()) return std::nullopt;
  return Circle{(c + mean).cast<float>(), float(std::sqrt(r2))};
}

}  // namespace graspsim::perception
