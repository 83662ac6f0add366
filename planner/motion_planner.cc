#include "planner/motion_planner.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include "common/seeds.h"
#include "planner/valid_ik.h"

#include <chrono>
#include <cmath>
#include <functional>
#include <numbers>

namespace graspsim::planner {

namespace ob = ompl::base;
namespace og = ompl::geometric;

const char* planStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSuccess: return "success";
    case PlanStatus::kStartInCollision: return "start_in_collision";
    case PlanStatus::kGoalInCollision: return "goal_in_collision";
    case PlanStatus::kTimeout: return "timeout";
    case PlanStatus::kApproximate: return "approximate";
    case PlanStatus::kInvalidRequest: return "invalid_request";
    case PlanStatus::kNoIk: return "no_ik";
    case PlanStatus::kPathInCollision: return "path_in_collision";
  }
  return "unknown";
}

namespace {

// A distinct, reproducible 32-bit seed per (query seed, generator).
uint32_t streamSeed(uint64_t seed, uint64_t generator) {
  const uint64_t x = common::deriveSeed(seed, common::SeedStream::kOmplGenerator, generator);
  return static_cast<uint32_t>(x) | 1u;  // OMPL treats seed 0 as "not set"
}

// OMPL's generators are seeded from one process-wide sequence; these subclasses reseed their
// own so that a query depends on its seed only.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

template <class Planner>
class Seeded : public Planner {
 public:
  Seeded(const ob::SpaceInformationPtr& si, uint32_t seed) : Planner(si) { this->rng_.setLocalSeed(seed); }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, uint32_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

// An OMPL state of the arm's dof-dimensional space (it does not know its own size).
ArmVector toArm(const ob::State* s, int dof) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  ArmVector q(dof);
  for (int i = 0; i < dof; ++i) q[i] = r->values[i];
  return q;
}

void fromArm(const ArmVector& q, ob::State* s) {
  auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  for (int i = 0; i < q.size(); ++i) r->values[i] = q[i];
}

// Checks a motion at equal steps chosen so that no robot point moves more than the bound.
class PointMotionValidator : public ob::MotionValidator {
 public:
  PointMotionValidator(const ob::SpaceInformationPtr& si, const ValidityChecker& checker,
                       const ArmVector& reach, double max_point_motion)
      : ob::MotionValidator(si), checker_(checker), reach_(reach), bound_(max_point_motion) {}

  // Bisection order (odd multiples of halving strides): a collision is usually found after a
  // few checks instead of after half the segment.
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const ArmVector a = toArm(s1, dof()), b = toArm(s2, dof());
    const int n = motionSteps(a, b, reach_, bound_);
    int stride = 1;
    while (stride * 2 <= n) stride *= 2;
    for (; stride >= 1; stride /= 2) {
      for (int k = stride; k <= n; k += 2 * stride) {
        if (!checker_.isValid(a + (b - a) * (static_cast<double>(k) / n))) {
          invalid_++;
          return false;
        }
      }
    }
    valid_++;
    return true;
  }

  // In order from s1, since the caller wants the last valid state before the first invalid one.
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const ArmVector a = toArm(s1, dof()), b = toArm(s2, dof());
    const int n = motionSteps(a, b, reach_, bound_);
    for (int k = 1; k <= n; ++k) {
      if (!checker_.isValid(a + (b - a) * (static_cast<double>(k) / n))) {
        invalid_++;
        const double t = static_cast<double>(k - 1) / n;
        if (last_valid.first != nullptr) fromArm(a + (b - a) * t, last_valid.first);
        last_valid.second = t;
        return false;
      }
    }
    valid_++;
    return true;
  }

 private:
  int dof() const { return static_cast<int>(reach_.size()); }

  const ValidityChecker& checker_;
  ArmVector reach_;
  double bound_;
};

// OMPL's default range is a fifth of the space's extent: with +-2 pi joints that is ~6 rad per
// extension, mostly invalid and expensive to check. A shorter one plans faster here.
constexpr double kRange = 1.5;  // rad

template <class Planner>
ob::PlannerPtr withRange(std::shared_ptr<Planner> planner) {
  planner->setRange(kRange);
  return planner;
}

ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si, uint32_t seed) {
  if (name == "RRTConnect") return withRange(std::make_shared<Seeded<og::RRTConnect>>(si, seed));
  if (name == "RRTstar") return withRange(std::make_shared<Seeded<og::RRTstar>>(si, seed));
  if (name == "PRM") return std::make_shared<Seeded<og::PRM>>(si, seed);
  if (name == "KPIECE1") return withRange(std::make_shared<Seeded<og::KPIECE1>>(si, seed));
  if (name == "BiTRRT") return withRange(std::make_shared<og::BiTRRT>(si));  // draws only from samplers
  return nullptr;
}

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

ArmVector pointMotionPerRadian(const sim::Scene& scene) {
  const mjModel* m = scene.model();
  const sim::SceneIds& ids = scene.ids();
  // Each body's largest reach from its own origin: its geoms' bounding spheres.
  std::vector<double> extent(m->nbody, 0.0);
  for (int g = 0; g < m->ngeom; ++g) {
    const Eigen::Map<const Eigen::Vector3d> pos(m->geom_pos + 3 * g);
    extent[m->geom_bodyid[g]] = std::max(extent[m->geom_bodyid[g]], pos.norm() + m->geom_rbound[g]);
  }
  ArmVector r = ArmVector::Zero(scene.armDof());
  for (int i = 0; i < scene.armDof(); ++i) {
    const int joint_body = m->jnt_bodyid[m->dof_jntid[ids.arm_dof[i]]];
    for (int b = joint_body; b <= ids.last_robot_body; ++b) {
      // Chain length from the joint's body down to b bounds their distance in any pose.
      double chain = 0.0;
      int k = b;
      while (k != joint_body && k > 0) {
        chain += Eigen::Map<const Eigen::Vector3d>(m->body_pos + 3 * k).norm();
        k = m->body_parentid[k];
      }
      if (k != joint_body) continue;  // not in this joint's subtree
      r[i] = std::max(r[i], chain + extent[b]);
    }
  }
  return r;
}

int motionSteps(const ArmVector& from, const ArmVector& to, const ArmVector& reach, double max_point_motion) {
  const double motion = (to - from).cwiseAbs().dot(reach);
  return std::max(1, static_cast<int>(std::ceil(motion / max_point_motion)));
}

MotionPlanner::MotionPlanner(const sim::Scene& scene, const ValidityChecker& checker)
    : scene_(scene), checker_(checker), reach_(pointMotionPerRadian(scene)) {}

bool MotionPlanner::pathIsValid(const std::vector<ArmVector>& path, double max_point_motion,
                                std::string* why) const {
  for (size_t i = 0; i < path.size(); ++i) {
    if (!checker_.isValid(path[i], why)) return false;
    if (i + 1 == path.size()) break;
    const int n = motionSteps(path[i], path[i + 1], reach_, max_point_motion);
    for (int k = 1; k < n; ++k) {
      if (!checker_.isValid(path[i] + (path[i + 1] - path[i]) * (static_cast<double>(k) / n),
                            why)) {
        return false;
      }
    }
  }
  return true;
}

PlanResult MotionPlanner::plan(const ArmVector& start, const ArmVector& goal,
                               const PlannerOptions& options) const {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  auto done = [&](PlanStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    result.planning_time_s = secondsSince(t0);
    return result;
  };
  std::string why;
  if (!checker_.isValid(start, &why)) {
    return done(PlanStatus::kStartInCollision, "start state invalid: " + why);
  }
  if (!checker_.isValid(goal, &why)) {
    return done(PlanStatus::kGoalInCollision, "goal state invalid: " + why);
  }
  if (!(options.time_budget_s > 0) || !(options.max_point_motion > 0)) {
    return done(PlanStatus::kInvalidRequest, "time budget and point-motion bound must be positive");
  }

  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const int dof = scene_.armDof();
  auto space = std::make_shared<ob::RealVectorStateSpace>(dof);
  ob::RealVectorBounds bounds(dof);
  const ArmVector lower = scene_.armLowerLimits(), upper = scene_.armUpperLimits();
  // Each joint searches within half a turn beyond the span of start and goal: with +-2 pi
  // limits the full box is ~20x larger than any path needs, and sampling it wastes the budget.
  for (int i = 0; i < dof; ++i) {
    bounds.setLow(i, std::max(lower[i], std::min(start[i], goal[i]) - std::numbers::pi));
    bounds.setHigh(i, std::min(upper[i], std::max(start[i], goal[i]) + std::numbers::pi));
  }
  space->setBounds(bounds);
  uint64_t stream = 0;
  space->setStateSamplerAllocator([seed = options.seed, &stream](const ob::StateSpace* s) {
    return std::make_shared<SeededSampler>(s, streamSeed(seed, ++stream));
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([this, dof](const ob::State* s) { return checker_.isValid(toArm(s, dof)); });
  si->setMotionValidator(std::make_shared<PointMotionValidator>(si, checker_, reach_, options.max_point_motion));
  si->setup();

  ob::PlannerPtr planner = makePlanner(options.planner, si, streamSeed(options.seed, 1000));
  if (!planner) {
    return done(PlanStatus::kInvalidRequest, "unknown planner '" + options.planner +
                                                 "'; expected one of: RRTConnect, RRTstar, PRM, BiTRRT, KPIECE1");
  }
  // Replan (new streams) while the fine verification rejects a path and time remains.
  for (int attempt = 0;; ++attempt) {
    const double remaining = options.time_budget_s - secondsSince(t0);
    if (remaining <= 0) break;
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> s(space), g(space);
    fromArm(start, s.get());
    fromArm(goal, g.get());
    pdef->setStartAndGoalStates(s, g);
    planner->clear();
    planner->setProblemDefinition(pdef);
    planner->setup();
    const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(remaining));
    if (status == ob::PlannerStatus::APPROXIMATE_SOLUTION) {
      return done(PlanStatus::kApproximate, "only an approximate solution within " +
                                                std::to_string(options.time_budget_s) + " s");
    }
    if (status != ob::PlannerStatus::EXACT_SOLUTION) break;
    auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    if (options.simplify) {
      // Vertex reduction and shortcutting only: OMPL's full simplify() adds B-spline smoothing,
      // whose many extra states cost more checks than the whole search (measured 40-185 ms
      // against 12-19 ms); time parameterization smooths the path afterwards anyway.
      SeededSimplifier simplifier(si, streamSeed(options.seed, 2000 + attempt));
      simplifier.reduceVertices(*path);
      simplifier.shortcutPath(*path);
    }
    result.path.clear();
    for (const ob::State* st : path->getStates()) result.path.push_back(toArm(st, dof));
    if (options.verify_point_motion <= 0 ||
        pathIsValid(result.path, options.verify_point_motion, &why)) {
      return done(PlanStatus::kSuccess, "");
    }
    result.path.clear();
  }
  return done(PlanStatus::kTimeout, "no path within the time budget of " +
                                        std::to_string(options.time_budget_s) + " s (" + options.planner + ")");
}

PlanResult MotionPlanner::planToPose(const ArmVector& start, const Eigen::Isometry3d& X_WT,
                                     const ArmIk& ik, const PlannerOptions& options) const {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  if (!(options.time_budget_s > 0)) {
    result.status = PlanStatus::kInvalidRequest;
    result.message = "time budget must be positive";
    return result;
  }
  const ValidIkResult goals = validIkSolutions(ik, checker_, X_WT, start);
  if (!goals.ok()) {
    result.status = goals.kinematic_solutions == 0 ? PlanStatus::kNoIk : PlanStatus::kGoalInCollision;
    result.message = "goal pose: " + goals.comment;
    result.planning_time_s = secondsSince(t0);
    return result;
  }
  // An equal share of the budget per goal, nearest first: a timed-out search must not leave the
  // other IK branches untried.
  const std::size_t n = goals.solutions.size();
  result.status = PlanStatus::kTimeout;
  result.message = "no path to any of " + std::to_string(n) + " IK solutions within " +
                   std::to_string(options.time_budget_s) + " s";
  for (std::size_t k = 0; k < n; ++k) {
    PlannerOptions share = options;
    share.time_budget_s = (options.time_budget_s - secondsSince(t0)) / static_cast<double>(n - k);
    if (share.time_budget_s <= 0) break;
    const PlanResult r = plan(start, goals.solutions[k], share);
    if (r.ok() || r.status == PlanStatus::kStartInCollision) {
      result = r;
      break;
    }
  }
  result.planning_time_s = secondsSince(t0);
  return result;
}

PlanResult MotionPlanner::interpolate(const ArmVector& start, const ArmVector& goal,
                                      double max_point_motion) const {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  std::string why;
  if (!checker_.isValid(start, &why)) {
    result.status = PlanStatus::kStartInCollision;
    result.message = "start state invalid: " + why;
  } else if (!checker_.isValid(goal, &why)) {
    result.status = PlanStatus::kGoalInCollision;
    result.message = "goal state invalid: " + why;
  } else if (!pathIsValid({start, goal}, max_point_motion, &why)) {
    result.status = PlanStatus::kPathInCollision;
    result.message = "joint interpolation in collision: " + why;
  } else {
    result.status = PlanStatus::kSuccess;
    result.path = {start, goal};
  }
  result.planning_time_s = secondsSince(t0);
  return result;
}

}  // namespace graspsim::planner
