#include "planner/arm_ik.h"

#include <algorithm>

namespace graspsim::planner {
namespace {

constexpr double kDistinct = 1e-4;  // rad: numeric solutions closer than this are one

// Restarts need not reach the tolerances from far away as often as the seed does; fewer
// iterations bound the cost of an unreachable pose.
IkOptions restartOptions() {
  IkOptions options;
  options.max_iterations = 150;
  return options;
}

}  // namespace

ArmIk::ArmIk(const RobotModel& model, uint64_t restart_seed) : numeric_(model), restart_seed_(restart_seed) {
  try {
    analytic_.emplace(model);
  } catch (const UrIkError& e) {
    numeric_reason_ = e.what();
  }
}

IkSolutions ArmIk::solveTcp(const Eigen::Isometry3d& X_WT, const ArmVector& seed) const {
  if (analytic_) return analytic_->solveTcp(X_WT, seed);
  IkSolutions out;
  std::mt19937_64 rng(restart_seed_);
  const IkOptions options = restartOptions();
  double position_error = 0, rotation_error = 0;
  int iterations = 0;
  for (int attempt = 0; attempt <= kRestarts && out.count < IkSolutions::kMax; ++attempt) {
    ArmVector q = attempt == 0 ? seed : numeric_.randomStart(rng);
    if (!numeric_.descend(X_WT, q, options, position_error, rotation_error, iterations)) continue;
    q = numeric_.nearestEquivalent(q, seed);
    const bool known = std::any_of(out.q.begin(), out.q.begin() + out.count, [&q](const ArmVector& p) {
      return (p - q).cwiseAbs().maxCoeff() < kDistinct;
    });
    if (!known) out.q[out.count++] = q;
  }
  std::sort(out.q.begin(), out.q.begin() + out.count, [&seed](const ArmVector& a, const ArmVector& b) {
    return (a - seed).squaredNorm() < (b - seed).squaredNorm();
  });
  return out;
}

std::optional<ArmVector> ArmIk::nearestTcp(const Eigen::Isometry3d& X_WT, const ArmVector& seed) const {
  if (analytic_) {
    const IkSolutions solutions = analytic_->solveTcp(X_WT, seed);
    if (solutions.count == 0) return std::nullopt;
    return solutions.q[0];
  }
  ArmVector q = seed;
  double position_error = 0, rotation_error = 0;
  int iterations = 0;
  if (!numeric_.descend(X_WT, q, IkOptions{}, position_error, rotation_error, iterations)) return std::nullopt;
  return numeric_.nearestEquivalent(q, seed);
}

}  // namespace graspsim::planner
