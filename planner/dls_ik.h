// Numeric inverse kinematics for the arm's TCP by damped least squares on MuJoCo's site
// Jacobian, with joint limits and seeded random restarts. Works for any 6-joint chain in the
// scene; runs on its own mjData, so it never disturbs the simulation.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <random>
#include <string>

#include "sim/scene.h"

namespace graspsim::planner {

using sim::ArmVector;

struct IkOptions {
  int max_iterations = 300;
  double damping = 0.02;          // lambda of (J J^T + lambda^2 I)
  double position_tolerance = 1e-5;  // m
  double rotation_tolerance = 1e-4;  // rad
  double max_step = 0.3;          // largest joint change per iteration, rad
  int restarts = 20;              // random restarts after the seed fails
};

struct IkResult {
  bool ok = false;
  ArmVector q = ArmVector::Zero();
  double position_error = 0.0;  // m
  double rotation_error = 0.0;  // rad
  int iterations = 0;           // over all attempts
  std::string message;          // why it failed, when it did
};

class DlsIk {
 public:
  explicit DlsIk(std::shared_ptr<const sim::Scene> scene);
  ~DlsIk();
  DlsIk(const DlsIk&) = delete;
  DlsIk& operator=(const DlsIk&) = delete;

  // Pose of the TCP site in the world for q (the fingers and objects as in the reference).
  Eigen::Isometry3d tcpPose(const ArmVector& q);
  // Solves for X_W_TCP starting at seed; restarts draw from rng within the joint limits. Each
  // joint of the solution is the 2*pi-equivalent angle nearest to the seed's, within limits.
  IkResult solve(const Eigen::Isometry3d& X_W_target, const ArmVector& seed, std::mt19937_64& rng,
                 const IkOptions& options = {});
  // q with each joint replaced by its 2*pi-equivalent nearest to reference, within limits.
  ArmVector nearestEquivalent(const ArmVector& q, const ArmVector& reference) const;

 private:
  bool descend(const Eigen::Isometry3d& target, ArmVector& q, const IkOptions& options,
               double& pos_err, double& rot_err, int& iterations);
  std::shared_ptr<const sim::Scene> scene_;
  mjData* data_ = nullptr;
  ArmVector lower_, upper_;
};

// Rotation error as a world-frame rotation vector taking R to R_target.
Eigen::Vector3d rotationError(const Eigen::Matrix3d& R_target, const Eigen::Matrix3d& R);

}  // namespace graspsim::planner
