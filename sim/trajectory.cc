#include "sim/trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace graspsim::sim {
namespace {

// Min-jerk time scaling s(tau), tau in [0, 1], and its first two derivatives.
struct Scaling {
  double s, ds, dds;
};
Scaling minJerk(double tau) {
  const double t2 = tau * tau, t3 = t2 * tau;
  return {t3 * (10 - 15 * tau + 6 * t2), 30 * t2 * (1 - 2 * tau + t2), 60 * tau * (1 - 3 * tau + 2 * t2)};
}
// Peak of ds/dtau and |dds/dtau^2| of the min-jerk profile.
constexpr double kPeakVelocity = 1.875;
constexpr double kPeakAcceleration = 5.7735026918962576;

double minJerkDuration(double path_length_rad, double speed_scale) {
  const double v = kMaxJointVelocity * speed_scale, a = kMaxJointAcceleration * speed_scale;
  const double T = std::max(kPeakVelocity * path_length_rad / v,
                            std::sqrt(kPeakAcceleration * path_length_rad / a));
  return std::max(T, 0.05);
}

}  // namespace

JointTrajectory::JointTrajectory(std::vector<TrajectoryPoint> points) : points_(std::move(points)) {
  for (size_t i = 0; i < points_.size(); ++i) {
    if (i > 0 && !(points_[i].t > points_[i - 1].t)) {
      throw std::invalid_argument("JointTrajectory: knot times must increase strictly");
    }
    if (points_[i].q.size() != points_[0].q.size() || points_[i].qd.size() != points_[0].q.size()) {
      throw std::invalid_argument("JointTrajectory: knots of different joint counts");
    }
  }
}

JointSample JointTrajectory::sample(double t) const {
  if (points_.empty()) throw std::logic_error("JointTrajectory::sample on an empty trajectory");
  const ArmVector rest = ArmVector::Zero(points_.front().q.size());
  if (t <= points_.front().t) return {points_.front().q, rest, rest};
  if (t >= points_.back().t) return {points_.back().q, rest, rest};
  const auto it = std::upper_bound(points_.begin(), points_.end(), t,
                                   [](double v, const TrajectoryPoint& p) { return v < p.t; });
  const TrajectoryPoint& a = *(it - 1);
  const TrajectoryPoint& b = *it;
  const double h = b.t - a.t, s = (t - a.t) / h;
  const double s2 = s * s, s3 = s2 * s;
  // Cubic Hermite basis and its derivatives.
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  const double e00 = 12 * s - 6, e10 = 6 * s - 4, e01 = -12 * s + 6, e11 = 6 * s - 2;
  JointSample out;
  out.q = h00 * a.q + h10 * h * a.qd + h01 * b.q + h11 * h * b.qd;
  out.qd = (d00 * a.q + d10 * h * a.qd + d01 * b.q + d11 * h * b.qd) / h;
  out.qdd = (e00 * a.q + e10 * h * a.qd + e01 * b.q + e11 * h * b.qd) / (h * h);
  return out;
}

void JointTrajectory::append(const JointTrajectory& next) {
  if (next.empty()) return;
  if (!empty() && next.points_.front().q.size() != points_.front().q.size()) {
    throw std::invalid_argument("JointTrajectory::append: knots of different joint counts");
  }
  const double offset = duration();
  const bool first = points_.empty();
  for (size_t i = 0; i < next.points_.size(); ++i) {
    if (!first && i == 0) continue;  // the joining knot is already here
    TrajectoryPoint p = next.points_[i];
    p.t += first ? 0.0 : offset;
    points_.push_back(p);
  }
}

JointTrajectory minJerkMove(const ArmVector& q0, const ArmVector& q1, double speed_scale,
                            double knot_dt) {
  if (q0.size() != q1.size() || q0.size() == 0) {
    throw std::invalid_argument("minJerkMove: endpoints of " + std::to_string(q0.size()) + " and " +
                                std::to_string(q1.size()) + " joints");
  }
  // The largest single-joint change sets the duration: every joint's speed is bounded by it.
  const ArmVector delta = q1 - q0;
  const double L = delta.cwiseAbs().maxCoeff();
  if (L < 1e-12) return JointTrajectory({{0.0, q0, ArmVector::Zero(q0.size())}});
  const double T = minJerkDuration(L, speed_scale);
  const int n = std::max(2, static_cast<int>(std::ceil(T / knot_dt)) + 1);
  std::vector<TrajectoryPoint> pts(n);
  for (int k = 0; k < n; ++k) {
    const double tau = static_cast<double>(k) / (n - 1);
    const Scaling sc = minJerk(tau);
    pts[k] = {tau * T, q0 + sc.s * delta, delta * (sc.ds / T)};
  }
  pts.back().q = q1;
  return JointTrajectory(std::move(pts));
}

}  // namespace graspsim::sim
