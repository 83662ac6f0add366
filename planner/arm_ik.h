// Inverse kinematics of the planning robot, whatever its geometry: the closed-form UR solution
// when the chain is UR-type in any frame convention (planner/ur_ik), damped least squares from
// the seed and from fixed restarts otherwise (planner/dls_ik). The planner's stages, the motion
// planner and Cartesian paths all ask this one.
#pragma once

#include <optional>
#include <string>

#include "planner/dls_ik.h"
#include "planner/ur_ik.h"

namespace graspsim::planner {

class ArmIk {
 public:
  // `restart_seed` seeds the numeric restarts (unused by the analytic solver).
  ArmIk(const RobotModel& model, uint64_t restart_seed);

  bool analytic() const { return analytic_.has_value(); }
  // Why the chain is not UR-type, when it is not (UrIkError's message).
  const std::string& numericReason() const { return numeric_reason_; }
  const char* kind() const { return analytic() ? "analytic UR" : "numeric DLS"; }

  // Distinct solutions for the TCP pose, nearest to the seed first, each reproducing it (1e-6 m
  // and rad analytic, IkOptions' tolerances numeric). Numeric: from the seed, then from
  // kRestarts starts drawn from restart_seed anew at each call, so that the same query gives the
  // same answer.
  IkSolutions solveTcp(const Eigen::Isometry3d& X_WT, const ArmVector& seed) const;
  // The solution nearest the seed, for following a path: numeric descends from the seed only.
  std::optional<ArmVector> nearestTcp(const Eigen::Isometry3d& X_WT, const ArmVector& seed) const;

  static constexpr int kRestarts = 15;

 private:
  std::optional<UrIk> analytic_;
  std::string numeric_reason_;
  DlsIk numeric_;
  uint64_t restart_seed_;
};

}  // namespace graspsim::planner
