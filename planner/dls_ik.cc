#include "planner/dls_ik.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "planner/kinematics.h"

namespace graspsim::planner {

Eigen::Vector3d rotationError(const Eigen::Matrix3d& R_target, const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R_target * R.transpose());
  return aa.axis() * aa.angle();
}

ArmVector DlsIk::nearestEquivalent(const ArmVector& q, const ArmVector& reference) const {
  ArmVector out = q;
  for (int i = 0; i < model_.dof(); ++i) {
    const double turns = std::round((reference[i] - q[i]) / (2 * std::numbers::pi));
    const double wrapped = q[i] + 2 * std::numbers::pi * turns;
    if (wrapped >= model_.lower_limits[i] && wrapped <= model_.upper_limits[i]) out[i] = wrapped;
  }
  return out;
}

ArmVector DlsIk::randomStart(std::mt19937_64& rng) const {
  ArmVector q(model_.dof());
  for (int i = 0; i < model_.dof(); ++i) {
    const double lower = model_.lower_limits[i], upper = model_.upper_limits[i];
    double lo = std::max(lower, -std::numbers::pi), hi = std::min(upper, std::numbers::pi);
    if (!(lo < hi)) {  // a range wholly beyond +-pi: one turn of it
      lo = std::isfinite(lower) ? lower : upper - 2 * std::numbers::pi;
      hi = std::min(upper, lo + 2 * std::numbers::pi);
    }
    q[i] = lo < hi ? std::uniform_real_distribution<double>(lo, hi)(rng) : lo;
  }
  return q;
}

bool DlsIk::descend(const Eigen::Isometry3d& X_WT, ArmVector& q, const IkOptions& options,
                    double& position_error, double& rotation_error, int& iterations) const {
  if (q.size() != model_.dof()) {
    throw std::invalid_argument("DlsIk: " + std::to_string(q.size()) + " joint values for an arm of " +
                                std::to_string(model_.dof()));
  }
  q = q.cwiseMax(model_.lower_limits).cwiseMin(model_.upper_limits);
  Eigen::Matrix<double, 6, 1> e;
  const double l2 = options.damping * options.damping;
  for (int it = 0; it < options.max_iterations; ++it) {
    ++iterations;
    const ChainPoses poses = forwardKinematics(model_, q);
    e.head<3>() = X_WT.translation() - poses.X_WT.translation();
    e.tail<3>() = rotationError(X_WT.linear(), poses.X_WT.linear());
    position_error = e.head<3>().norm();
    rotation_error = e.tail<3>().norm();
    if (position_error < options.position_tolerance && rotation_error < options.rotation_tolerance) {
      return true;
    }
    const Jacobian J = tcpJacobian(model_, poses);
    // The damped pseudo-inverse step: for a seven-joint arm, of the steps that make the same
    // task progress, the one that moves the joints least.
    using Matrix6 = Eigen::Matrix<double, 6, 6>;
    const Eigen::LDLT<Matrix6> JJt(J * J.transpose() + l2 * Matrix6::Identity());
    const Eigen::Matrix<double, 6, 1> y = JJt.solve(e);
    ArmVector dq = ArmVector::Zero(model_.dof());  // zeroed: GCC 12 sees uninitialized storage otherwise
    dq.noalias() += J.transpose() * y;
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > options.max_step) dq *= options.max_step / largest;
    q = (q + dq).cwiseMax(model_.lower_limits).cwiseMin(model_.upper_limits);
  }
  return false;
}

IkResult DlsIk::solve(const Eigen::Isometry3d& X_WT, const ArmVector& seed, std::mt19937_64& rng,
                      const IkOptions& options) const {
  IkResult r;
  r.q = ArmVector::Zero(seed.size());
  double best_pos = INFINITY, best_rot = INFINITY;
  for (int attempt = 0; attempt <= options.restarts; ++attempt) {
    ArmVector q = attempt == 0 ? seed : randomStart(rng);
    if (descend(X_WT, q, options, r.position_error, r.rotation_error, r.iterations)) {
      r.ok = true;
      r.q = nearestEquivalent(q, seed);
      return r;
    }
    if (r.position_error < best_pos) {
      best_pos = r.position_error;
      best_rot = r.rotation_error;
    }
  }
  r.position_error = best_pos;
  r.rotation_error = best_rot;
  r.message = "no IK solution within " + std::to_string(options.restarts + 1) +
              " attempts (best residual " + std::to_string(best_pos * 1000) + " mm, " +
              std::to_string(best_rot) + " rad): out of reach or at a joint limit";
  return r;
}

}  // namespace graspsim::planner
