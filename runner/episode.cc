#include "runner/episode.h"

#include <chrono>
#include <cmath>
#include <optional>

#include "planner/cartesian_path.h"
#include "planner/collision_checker.h"
#include "planner/motion_planner.h"
#include "planner/planning_scene.h"
#include "planner/robot_model.h"
#include "planner/time_parameterization.h"
#include "planner/valid_ik.h"
#include "sim/checks.h"
#include "sim/controller.h"
#include "sim/mujoco_setup.h"
#include "sim/seeds.h"
#include "runner/executor.h"

namespace graspsim::runner {

using sim::ArmVector;
using Clock = std::chrono::steady_clock;

const char* outcomeName(EpisodeOutcome outcome) {
  switch (outcome) {
    case EpisodeOutcome::kSuccess: return "success";
    case EpisodeOutcome::kPerceptionMiss: return "perception_miss";
    case EpisodeOutcome::kNoGrasp: return "no_grasp";
    case EpisodeOutcome::kMissedGrasp: return "missed_grasp";
    case EpisodeOutcome::kSlipped: return "slipped";
    case EpisodeOutcome::kDropped: return "dropped";
    case EpisodeOutcome::kCollision: return "collision";
    case EpisodeOutcome::kIkFailed: return "ik_failed";
    case EpisodeOutcome::kPlanningFailed: return "planning_failed";
    case EpisodeOutcome::kDiverged: return "diverged";
    case EpisodeOutcome::kTimeout: return "timeout";
    case EpisodeOutcome::kPlaceFailed: return "place_failed";
  }
  return "unknown";
}

const char* layerName(FailureLayer layer) {
  switch (layer) {
    case FailureLayer::kPerception: return "perception";
    case FailureLayer::kGrasp: return "grasp";
    case FailureLayer::kIk: return "ik";
    case FailureLayer::kPlanning: return "planning";
    case FailureLayer::kControl: return "control";
    case FailureLayer::kPhysics: return "physics";
    case FailureLayer::kBudget: return "budget";
  }
  return "unknown";
}

namespace {
struct ReasonInfo {
  const char* name;
  FailureLayer layer;
  EpisodeOutcome outcome;
};
ReasonInfo infoOf(FailureReason reason) {
  using L = FailureLayer;
  using O = EpisodeOutcome;
  switch (reason) {
    case FailureReason::kNoTargetDetected: return {"no_target_detected", L::kPerception, O::kPerceptionMiss};
    case FailureReason::kNoGraspCandidate: return {"no_grasp_candidate", L::kGrasp, O::kNoGrasp};
    case FailureReason::kNoIkSolution: return {"no_ik_solution", L::kIk, O::kIkFailed};
    case FailureReason::kNoMotionPlan: return {"no_motion_plan", L::kPlanning, O::kPlanningFailed};
    case FailureReason::kPlanningTimeout: return {"planning_timeout", L::kPlanning, O::kPlanningFailed};
    case FailureReason::kUnplannedContact: return {"unplanned_contact", L::kControl, O::kCollision};
    case FailureReason::kPadsMissed: return {"pads_missed", L::kPhysics, O::kMissedGrasp};
    case FailureReason::kSlipped: return {"slipped", L::kPhysics, O::kSlipped};
    case FailureReason::kDropped: return {"dropped", L::kPhysics, O::kDropped};
    case FailureReason::kNotPlaced: return {"not_placed", L::kPhysics, O::kPlaceFailed};
    case FailureReason::kDiverged: return {"diverged", L::kPhysics, O::kDiverged};
    case FailureReason::kSimTimeBudget: return {"sim_time_budget", L::kBudget, O::kTimeout};
    case FailureReason::kWallTimeBudget: return {"wall_time_budget", L::kBudget, O::kTimeout};
  }
  return {"unknown", L::kPhysics, O::kDiverged};
}
}  // namespace

const char* reasonName(FailureReason reason) { return infoOf(reason).name; }
FailureLayer layerOf(FailureReason reason) { return infoOf(reason).layer; }
EpisodeOutcome outcomeOf(FailureReason reason) { return infoOf(reason).outcome; }

nlohmann::json FailureCause::toJson() const {
  return {{"layer", layerName(layer())}, {"reason", reasonName(reason)}, {"stage", stage}, {"message", message}};
}

GraspPose oracleSideGrasp(const sim::ObjectInstance& object, const Eigen::Vector3d& p_W_base,
                          double table_height, double yaw_offset) {
  const Eigen::Vector3d centre = object.X_WO.translation();
  Eigen::Vector3d radial = centre - p_W_base;
  radial.z() = 0;
  const Eigen::Vector3d approach =
      Eigen::AngleAxisd(yaw_offset, Eigen::Vector3d::UnitZ()) * radial.normalized();
  // TCP frame: z along the approach, y (finger closing) horizontal, x = y x z points down.
  const Eigen::Vector3d y = Eigen::Vector3d::UnitZ().cross(approach).normalized();
  GraspPose g;
  g.X_W_TCP.linear().col(0) = y.cross(approach);
  g.X_W_TCP.linear().col(1) = y;
  g.X_W_TCP.linear().col(2) = approach;
  const double top = centre.z() + object.height / 2;
  constexpr double kBelowTop = 0.05;  // grasp depth below the top
  // With a horizontal approach the wrist links (radius 0.04 m) are level with the TCP.
  constexpr double kWristClearance = 0.06;
  const double z = std::max(top - std::min(kBelowTop, object.height / 2),
                            table_height + kWristClearance);
  g.X_W_TCP.translation() = Eigen::Vector3d(centre.x(), centre.y(), z);
  return g;
}

namespace {

Eigen::Isometry3d translated(const Eigen::Isometry3d& X, const Eigen::Vector3d& d) {
  Eigen::Isometry3d out = X;
  out.translation() += d;
  return out;
}

// Joint waypoints of a straight TCP line from q_start to X_WT_goal: the planner's Cartesian path,
// accepted only when complete.
bool straightLine(const planner::CartesianPlanner& lines, const ArmVector& q_start,
                  const Eigen::Isometry3d& X_WT_goal, std::vector<ArmVector>& out, std::string& why) {
  const planner::CartesianPathResult r = lines.plan(q_start, X_WT_goal);
  if (!r.complete()) {
    why = r.comment;
    return false;
  }
  out = r.path;
  return true;
}

struct PickPlan {
  ArmVector above;                  // above the pre-grasp pose
  std::vector<ArmVector> transit;   // home to above, planned by OMPL around the known objects
  std::vector<ArmVector> descend, approach, lift;
  double travel = 0.0;  // largest joint change from home to above, rad
};

// Completes the oracle pick from one IK solution above the pre-grasp pose: the straight lines
// down, in and up, each checked for contacts; nullopt with `why` on failure.
// The straight-line segments near the target are checked against the true objects (the
// oracle's premise: it knows them), unpadded; on the approach the fingers may touch the target.
constexpr double kLineCheckPointMotion = 0.005;  // m, see PlannerOptions::max_point_motion

struct TruthCheckers {
  const planner::MotionPlanner& untouched;
  const planner::MotionPlanner& fingers_on_target;
};

bool linesFree(const planner::MotionPlanner& truth, const std::vector<ArmVector>& path, std::string& why) {
  return truth.pathIsValid(path, kLineCheckPointMotion, &why);
}

std::optional<PickPlan> planPick(const planner::CartesianPlanner& lines, const TruthCheckers& truth,
                                 const GraspPose& grasp, const ArmVector& above, const ArmVector& home,
                                 const sim::Scenario& sc, std::string& why) {
  const Eigen::Vector3d approach_dir = grasp.X_W_TCP.linear().col(2);
  const Eigen::Isometry3d pregrasp = translated(grasp.X_W_TCP, -sc.task.approach_min * approach_dir);
  const Eigen::Isometry3d lifted = translated(grasp.X_W_TCP, Eigen::Vector3d(0, 0, sc.task.lift));
  PickPlan plan;
  plan.above = above;
  plan.travel = (plan.above - home).cwiseAbs().maxCoeff();
  if (!straightLine(lines, plan.above, pregrasp, plan.descend, why) ||
      !linesFree(truth.untouched, plan.descend, why)) {
    why = "descent to pre-grasp: " + why;
    return std::nullopt;
  }
  if (!straightLine(lines, plan.descend.back(), grasp.X_W_TCP, plan.approach, why) ||
      !linesFree(truth.fingers_on_target, plan.approach, why)) {
    why = "approach: " + why;
    return std::nullopt;
  }
  if (!straightLine(lines, plan.approach.back(), lifted, plan.lift, why)) {
    why = "lift: " + why;
    return std::nullopt;
  }
  return plan;
}

// Tries both finger orientations and every collision-free analytic IK solution above the
// pre-grasp pose; then plans the transit from home for the candidates in order of joint travel
// and keeps the first that works.
std::optional<PickPlan> planOraclePick(const planner::MotionPlanner& free_space,
                                       const planner::CollisionChecker& known_scene,
                                       const planner::CartesianPlanner& lines,
                                       const TruthCheckers& truth,
                                       const GraspPose& grasp, const ArmVector& home,
                                       const sim::Scenario& sc, uint64_t seed, std::string& why,
                                       bool& kinematically_feasible) {
  const planner::UrIk ik(lines.model());
  std::vector<PickPlan> candidates;
  for (int flip = 0; flip < 2; ++flip) {
    GraspPose g = grasp;
    if (flip == 1) g.X_W_TCP.linear() = g.X_W_TCP.linear() * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d approach_dir = g.X_W_TCP.linear().col(2);
    const Eigen::Isometry3d above =
        translated(g.X_W_TCP, -sc.task.approach_min * approach_dir + Eigen::Vector3d(0, 0, 0.15));
    const planner::ValidIkResult solutions = planner::validIkSolutions(ik, known_scene, above, home);
    if (!solutions.ok() && why.empty()) why = "above pre-grasp: " + solutions.comment;
    for (const ArmVector& q_above : solutions.solutions) {
      std::string why_this;
      std::optional<PickPlan> p = planPick(lines, truth, g, q_above, home, sc, why_this);
      if (!p) {
        if (why.empty()) why = why_this;
        continue;
      }
      candidates.push_back(std::move(*p));
    }
  }
  kinematically_feasible |= !candidates.empty();
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const PickPlan& a, const PickPlan& b) { return a.travel < b.travel; });
  for (PickPlan& c : candidates) {
    planner::PlannerOptions opt;
    opt.seed = sim::deriveSeed(seed, sim::SeedStream::kMotionQuery, 0);
    opt.time_budget_s = 1.0;
    const planner::PlanResult r = free_space.plan(home, c.above, opt);
    if (r.ok()) {
      c.transit = r.path;
      return std::move(c);
    }
    why = "transit to above pre-grasp: " + r.message;
  }
  return std::nullopt;
}

double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

}  // namespace

EpisodeResult runOraclePick(const sim::Scenario& sc, uint64_t seed, const EpisodeOptions& options) {
  const Clock::time_point wall_start = Clock::now();
  EpisodeResult result;
  result.scenario = sc.file;
  result.seed = seed;

  Clock::time_point t = Clock::now();
  const sim::SceneInstance instance = sim::sample(sc, seed);
  const auto scene = sim::Scene::compile(instance);
  sim::World world(scene);
  result.timings_ms["build"] = msSince(t);

  if (options.capture && !instance.cameras.empty()) {
    t = Clock::now();
    sim::Renderer renderer(scene);
    std::mt19937_64 noise_rng(sim::deriveSeed(seed, sim::SeedStream::kCameraNoise, 0));
    result.frame = renderer.capture(world, 0, &noise_rng);
    result.has_frame = true;
    result.timings_ms["render"] = msSince(t);
  }

  const int target = instance.targetIndex();
  const sim::ObjectInstance& object = instance.objects[target];
  sim::Controller controller(*scene);
  Executor exec(world, controller, sc, target, wall_start);

  // Plan from the true pose.
  t = Clock::now();
  const ArmVector home = world.armQ();
  // The planner knows the objects as they are: that is the oracle's premise.
  const planner::CollisionChecker collision_checker(planner::PlanningScene(sc, instance.objects));
  const planner::MotionPlanner free_space(collision_checker);
  const planner::RobotModel robot = planner::RobotModel::fromMujoco(*scene);
  const planner::CartesianPlanner lines(robot);
  planner::PlanningScene truth_scene(sc, instance.objects, /*padding=*/0.0);
  const planner::CollisionChecker truth_checker(truth_scene);
  truth_scene.allowedCollisions().allow(truth_scene.fingerBodies(), {truth_scene.objectBody(target)});
  const planner::CollisionChecker touching_checker(truth_scene);
  const planner::MotionPlanner truth_untouched(truth_checker), truth_touching(touching_checker);
  const TruthCheckers truth{truth_untouched, truth_touching};
  std::string why;
  std::optional<PickPlan> plan;
  bool kinematically_feasible = false;  // some grasp had IK and clear straight-line segments
  // Straight from the base first; near the base the wrist does not fit behind a radial
  // approach, so turn the approach around the object.
  for (const double yaw_deg : {0.0, 30.0, -30.0, 60.0, -60.0, 90.0, -90.0}) {
    const GraspPose grasp =
        oracleSideGrasp(object, sc.robot.base_position, sc.table.height, yaw_deg * M_PI / 180);
    std::string why_this;
    plan = planOraclePick(free_space, collision_checker, lines, truth, grasp, home, sc,
                          seed, why_this, kinematically_feasible);
    if (plan) break;
    if (why.empty()) why = why_this;
  }
  result.timings_ms["plan"] = msSince(t);
  result.stages.push_back({"plan", plan.has_value(), 0.0, 0.0, plan ? "" : why});

  if (!plan) {
    result.failure = FailureCause{kinematically_feasible ? FailureReason::kNoMotionPlan : FailureReason::kNoIkSolution,
                                  "plan", why};
    finishEpisode(exec, world, wall_start, result);
    return result;
  }
  // Free motion at half the limits, the moves near the object slower still.
  auto timed = [&](const std::vector<ArmVector>& path, double scale) {
    return planner::timeParameterize(path, robot, {.velocity_scale = scale, .acceleration_scale = scale});
  };
  SegmentResult f = exec.follow(timed(plan->transit, 0.5), "move_to_above_pregrasp");
  if (!f) f = exec.follow(timed(plan->descend, 0.3), "descend_to_pregrasp");
  if (!f) f = exec.follow(timed(plan->approach, 0.1), "approach");
  if (!f) f = exec.close("close");
  if (!f) f = exec.follow(timed(plan->lift, 0.1), "lift");
  if (!f) f = exec.holdAndJudge(sc.task.hold, "hold");
  result.failure = std::move(f);
  finishEpisode(exec, world, wall_start, result);
  return result;
}

namespace {
// A task tree without its compute times, which vary from run to run.
void withoutTimes(nlohmann::json& node) {
  node.erase("time_ms");
  for (nlohmann::json& child : node["children"]) withoutTimes(child);
}
}  // namespace

nlohmann::json toJson(const EpisodeResult& r, bool with_timings) {
  nlohmann::json j;
  j["scenario"] = r.scenario;
  j["seed"] = r.seed;
  j["outcome"] = outcomeName(r.outcome());
  j["success"] = r.success();
  j["message"] = r.message();
  j["failure"] = r.failure ? r.failure->toJson() : nlohmann::json();
  j["sim_time_s"] = r.sim_time_s;
  j["metrics"] = r.metrics;
  nlohmann::json stages = nlohmann::json::array();
  for (const StageReport& s : r.stages) {
    stages.push_back({{"name", s.name}, {"ok", s.ok}, {"start_s", s.start_s}, {"end_s", s.end_s},
                      {"comment", s.comment}});
  }
  j["stages"] = stages;
  if (!r.perception.is_null()) j["perception"] = r.perception;
  if (!r.attempts.is_null()) j["attempts"] = r.attempts;
  if (!r.task.is_null()) {
    j["task"] = r.task;
    if (!with_timings) withoutTimes(j["task"]);
  }
  if (with_timings) {
    j["wall_time_s"] = r.wall_time_s;
    j["timings_ms"] = r.timings_ms;
  }
  return j;
}

}  // namespace graspsim::runner
