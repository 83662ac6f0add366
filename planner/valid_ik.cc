#include "planner/valid_ik.h"

namespace graspsim::planner {

ValidIkResult validIkSolutions(const ArmIk& ik, const ValidityChecker& checker,
                               const Eigen::Isometry3d& X_WT, const ArmVector& seed) {
  const IkSolutions kinematic = ik.solveTcp(X_WT, seed);
  ValidIkResult result;
  result.kinematic_solutions = kinematic.count;
  std::string first_reason;
  for (int k = 0; k < kinematic.count; ++k) {
    std::string why;
    if (checker.isValid(kinematic.q[k], &why)) {
      result.solutions.push_back(kinematic.q[k]);
    } else if (first_reason.empty()) {
      first_reason = why;
    }
  }
  if (kinematic.count == 0) {
    result.comment = "no IK solution: out of reach or outside the joint limits";
  } else if (result.solutions.empty()) {
    result.comment = std::to_string(kinematic.count) + " of " + std::to_string(kinematic.count) +
                     " IK solutions in collision, e.g. " + first_reason;
  }
  return result;
}

}  // namespace graspsim::planner
