// Numeric inverse kinematics of the TCP by damped least squares on the chain's own Jacobian
// (planner/kinematics), with joint limits and seeded random restarts. Works for any revolute
// chain of six or seven joints; holds no state between calls, so one solver may serve several
// threads.
#pragma once

#include <Eigen/Geometry>
#include <random>
#include <string>

#include "planner/robot_model.h"

namespace graspsim::planner {

struct IkOptions {
  int max_iterations = 300;
  double damping = 0.02;             // lambda of (J J^T + lambda^2 I)
  double position_tolerance = 1e-5;  // m
  double rotation_tolerance = 1e-4;  // rad
  double max_step = 0.3;             // largest joint change per iteration, rad
  int restarts = 20;                 // random restarts after the seed fails
};

struct IkResult {
  bool ok = false;
  ArmVector q;  // the solution when ok (zeros otherwise), sized like the seed
  double position_error = 0.0;  // m
  double rotation_error = 0.0;  // rad
  int iterations = 0;           // over all attempts
  std::string message;          // why it failed, when it did
};

class DlsIk {
 public:
  explicit DlsIk(const RobotModel& model) : model_(model) {}

  // Solves for X_WT starting at seed; restarts draw from rng within the joint limits (and
  // within +-pi). Each joint of the solution is the 2*pi-equivalent angle nearest to the seed's,
  // within limits.
  IkResult solve(const Eigen::Isometry3d& X_WT, const ArmVector& seed, std::mt19937_64& rng,
                 const IkOptions& options = {}) const;
  // Iterates from q (clamped to the limits) until X_WT is reached or the iterations run out;
  // q is where it stopped. Adds to iterations; sets the residuals of the last iterate.
  bool descend(const Eigen::Isometry3d& X_WT, ArmVector& q, const IkOptions& options,
               double& position_error, double& rotation_error, int& iterations) const;
  // A start for a restart: uniform within the limits, and within +-pi.
  ArmVector randomStart(std::mt19937_64& rng) const;
  // q with each joint replaced by its 2*pi-equivalent nearest to reference, within limits.
  ArmVector nearestEquivalent(const ArmVector& q, const ArmVector& reference) const;

  const RobotModel& model() const { return model_; }

 private:
  RobotModel model_;
};

// The rotation vector taking R to R_target (world frame), rad.
Eigen::Vector3d rotationError(const Eigen::Matrix3d& R_target, const Eigen::Matrix3d& R);

}  // namespace graspsim::planner
