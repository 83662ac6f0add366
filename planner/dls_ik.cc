#include "planner/dls_ik.h"

#include <algorithm>
#include <cmath>

namespace graspsim::planner {

Eigen::Vector3d rotationError(const Eigen::Matrix3d& R_target, const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R_target * R.transpose());
  return aa.axis() * aa.angle();
}

ArmVector DlsIk::nearestEquivalent(const ArmVector& q, const ArmVector& reference) const {
  ArmVector out = q;
  for (int i = 0; i < sim::kArmDof; ++i) {
    const double turns = std::round((reference[i] - q[i]) / (2 * M_PI));
    const double wrapped = q[i] + 2 * M_PI * turns;
    if (wrapped >= lower_[i] && wrapped <= upper_[i]) out[i] = wrapped;
  }
  return out;
}

DlsIk::DlsIk(std::shared_ptr<const sim::Scene> scene)
    : scene_(std::move(scene)),
      data_(mj_makeData(scene_->model())),
      lower_(scene_->armLowerLimits()),
      upper_(scene_->armUpperLimits()) {}

DlsIk::~DlsIk() { mj_deleteData(data_); }

Eigen::Isometry3d DlsIk::tcpPose(const ArmVector& q) {
  const sim::SceneIds& ids = scene_->ids();
  for (int i = 0; i < sim::kArmDof; ++i) data_->qpos[ids.arm_qpos[i]] = q[i];
  mj_kinematics(scene_->model(), data_);
  return sim::sitePose(scene_->model(), data_, ids.tcp_site);
}

bool DlsIk::descend(const Eigen::Isometry3d& target, ArmVector& q, const IkOptions& options,
                    double& pos_err, double& rot_err, int& iterations) {
  const mjModel* m = scene_->model();
  const sim::SceneIds& ids = scene_->ids();
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jacp(3, m->nv), jacr(3, m->nv);
  Eigen::Matrix<double, 6, 6> J;
  Eigen::Matrix<double, 6, 1> e;
  for (int it = 0; it < options.max_iterations; ++it) {
    ++iterations;
    const Eigen::Isometry3d X = tcpPose(q);
    e.head<3>() = target.translation() - X.translation();
    e.tail<3>() = rotationError(target.linear(), X.linear());
    pos_err = e.head<3>().norm();
    rot_err = e.tail<3>().norm();
    if (pos_err < options.position_tolerance && rot_err < options.rotation_tolerance) return true;
    mj_comPos(m, data_);
    mj_jacSite(m, data_, jacp.data(), jacr.data(), ids.tcp_site);
    for (int i = 0; i < sim::kArmDof; ++i) {
      J.block<3, 1>(0, i) = jacp.col(ids.arm_dof[i]);
      J.block<3, 1>(3, i) = jacr.col(ids.arm_dof[i]);
    }
    const double l2 = options.damping * options.damping;
    ArmVector dq = J.transpose() * (J * J.transpose() + l2 * Eigen::Matrix<double, 6, 6>::Identity()).ldlt().solve(e);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > options.max_step) dq *= options.max_step / largest;
    q = (q + dq).cwiseMax(lower_).cwiseMin(upper_);
  }
  return false;
}

IkResult DlsIk::solve(const Eigen::Isometry3d& X_W_target, const ArmVector& seed,
                      std::mt19937_64& rng, const IkOptions& options) {
  IkResult r;
  double best_pos = INFINITY, best_rot = INFINITY;
  ArmVector q = seed.cwiseMax(lower_).cwiseMin(upper_);
  for (int attempt = 0; attempt <= options.restarts; ++attempt) {
    if (attempt > 0) {
      for (int i = 0; i < sim::kArmDof; ++i) {
        q[i] = std::uniform_real_distribution<double>(std::max(lower_[i], -M_PI),
                                                      std::min(upper_[i], M_PI))(rng);
      }
    }
    if (descend(X_W_target, q, options, r.position_error, r.rotation_error, r.iterations)) {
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
