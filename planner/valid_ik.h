// IK that rejects colliding solutions: the IK solutions of a TCP pose (ArmIk: analytic or
// numeric) that the validity checker accepts, nearest to the seed first.
#pragma once

#include <string>
#include <vector>

#include "planner/collision_checker.h"
#include "planner/arm_ik.h"

namespace graspsim::planner {

struct ValidIkResult {
  std::vector<ArmVector> solutions;  // valid ones, nearest to the seed first
  int kinematic_solutions = 0;       // before the validity check
  std::string comment;               // why none is left, when none is ("2 of 2 in collision: ...")
  bool ok() const { return !solutions.empty(); }
};

ValidIkResult validIkSolutions(const ArmIk& ik, const ValidityChecker& checker,
                               const Eigen::Isometry3d& X_WT, const ArmVector& seed);

}  // namespace graspsim::planner
