#include "tools/episode.h"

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

namespace graspsim::runner {

using sim::ArmVector;
using Clock = std::chrono::steady_clock;

const char* outcomeName(EpisodeOutcome outcome) {
  switch (outcome) {
    case EpisodeOutcome::kSuccess: return "success";
    case EpisodeOutcome::kMissed: return "missed";
    case EpisodeOutcome::kSlipped: return "slipped";
    case EpisodeOutcome::kDropped: return "dropped";
    case EpisodeOutcome::kCollision: return "collision";
    case EpisodeOutcome::kIkFailed: return "ik_failed";
    case EpisodeOutcome::kPlanningFailed: return "planning_failed";
    case EpisodeOutcome::kDiverged: return "diverged";
    case EpisodeOutcome::kTimeout: return "timeout";
  }
  return "unknown";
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
// The straight-line segments near the target are checked against the scene itself (the oracle's
// premise: it knows the true objects), unpadded, the fingers allowed to touch the target.
constexpr double kLineCheckPointMotion = 0.005;  // m, see PlannerOptions::max_point_motion

bool linesFree(const planner::MotionPlanner& truth, const std::vector<ArmVector>& path,
               int allowed_object, std::string& why) {
  return truth.pathIsValid(path, kLineCheckPointMotion, allowed_object, &why);
}

std::optional<PickPlan> planPick(const planner::CartesianPlanner& lines, const planner::MotionPlanner& truth,
                                 const GraspPose& grasp, const ArmVector& above, const ArmVector& home,
                                 int target, const sim::Scenario& sc, std::string& why) {
  const Eigen::Vector3d approach_dir = grasp.X_W_TCP.linear().col(2);
  const Eigen::Isometry3d pregrasp = translated(grasp.X_W_TCP, -sc.task.approach_min * approach_dir);
  const Eigen::Isometry3d lifted = translated(grasp.X_W_TCP, Eigen::Vector3d(0, 0, sc.task.lift));
  PickPlan plan;
  plan.above = above;
  plan.travel = (plan.above - home).cwiseAbs().maxCoeff();
  if (!straightLine(lines, plan.above, pregrasp, plan.descend, why) ||
      !linesFree(truth, plan.descend, -1, why)) {
    why = "descent to pre-grasp: " + why;
    return std::nullopt;
  }
  if (!straightLine(lines, plan.descend.back(), grasp.X_W_TCP, plan.approach, why) ||
      !linesFree(truth, plan.approach, target, why)) {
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
                                       const planner::MotionPlanner& truth,
                                       const GraspPose& grasp, const ArmVector& home, int target,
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
      std::optional<PickPlan> p = planPick(lines, truth, g, q_above, home, target, sc, why_this);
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
    opt.seed = seed;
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

// Steps the world at 1 kHz with every physical check, records failures into the result.
class Executor {
 public:
  Executor(sim::World& world, sim::Controller& controller, const sim::Scenario& sc, int target,
           EpisodeResult& result, Clock::time_point wall_start)
      : world_(world), controller_(controller), sc_(sc), target_(target), result_(result),
        wall_start_(wall_start) {}

  // Follows traj to its end plus `settle` seconds.
  bool follow(const sim::JointTrajectory& traj, const std::string& stage, double settle = 0.2) {
    begin(stage);
    controller_.setTrajectory(traj, now());
    const double end = now() + traj.duration() + settle;
    while (now() < end) {
      if (!step()) return false;
    }
    return finish(true, "");
  }

  // Closes the gripper with the scenario's force until the fingers stop, then checks contact.
  bool close(const std::string& stage) {
    begin(stage);
    controller_.setGripper(sim::GripperMode::kClose, sc_.gripper.grip_force);
    constexpr double kMaxClose = 1.5, kStillFor = 0.1, kStillSpeed = 1e-3;  // s, s, m/s
    double still = 0, prev = world_.gripperWidth();
    const double start = now();
    while (now() - start < kMaxClose && still < kStillFor) {
      if (!step()) return false;
      const double w = world_.gripperWidth();
      still = std::abs(w - prev) / 0.001 < kStillSpeed ? still + 0.001 : 0.0;
      prev = w;
    }
    result_.metrics["grip_width_m"] = world_.gripperWidth();
    const sim::PadContacts pads = sim::padContacts(world_, target_);
    if (!pads.both() || world_.gripperWidth() < 0.002) {
      result_.outcome = EpisodeOutcome::kMissed;
      return finish(false, std::string("after closing, ") +
                               (pads.left ? "" : "the left pad ") +
                               (!pads.left && !pads.right ? "and " : "") +
                               (pads.right ? "" : "the right pad ") + "do not touch '" +
                               sc_.task.target + "' (width " +
                               std::to_string(world_.gripperWidth() * 1000) + " mm)");
    }
    // From here on the target may touch the table and is tracked relative to the TCP.
    X_TCP_O_ = world_.tcpPose().inverse() * world_.objectPose(target_);
    return finish(true, "");
  }

  bool hold(double seconds, const std::string& stage) {
    begin(stage);
    const double end = now() + seconds;
    const Eigen::Vector3d p_TCP_O = (world_.tcpPose().inverse() * world_.objectPose(target_)).translation();
    double hold_slip = 0;
    while (now() < end) {
      if (!step()) return false;
      const Eigen::Vector3d p = (world_.tcpPose().inverse() * world_.objectPose(target_)).translation();
      hold_slip = std::max(hold_slip, (p - p_TCP_O).norm());
    }
    result_.metrics["hold_slip_m"] = hold_slip;
    return finish(true, "");
  }

  double now() const { return world_.data()->time; }
  double maxSlip() const { return max_slip_; }
  double controlMs() const { return control_ms_; }

 private:
  void begin(const std::string& stage) {
    result_.stages.push_back({stage, true, now(), now(), ""});
    stage_clock_ = Clock::now();
  }
  bool finish(bool ok, const std::string& comment) {
    StageReport& s = result_.stages.back();
    s.ok = ok;
    s.end_s = now();
    s.comment = comment;
    control_ms_ += std::chrono::duration<double, std::milli>(Clock::now() - stage_clock_).count();
    if (!ok) result_.message = s.name + ": " + comment;
    return ok;
  }

  // One control step and the checks that apply at every step.
  bool step() {
    try {
      sim::controlStep(world_, controller_);
    } catch (const sim::MujocoError& e) {
      result_.outcome = EpisodeOutcome::kDiverged;
      return finish(false, e.what());
    }
    if (const std::string fault = sim::simulationFault(world_); !fault.empty()) {
      result_.outcome = EpisodeOutcome::kDiverged;
      return finish(false, "simulation diverged: " + fault);
    }
    const std::string contact = sim::unexpectedRobotContact(world_, target_);
    if (!contact.empty()) {
      result_.outcome = EpisodeOutcome::kCollision;
      return finish(false, "unplanned contact " + contact + " at t = " + std::to_string(now()) + " s");
    }
    if (X_TCP_O_) {
      const Eigen::Vector3d p = (world_.tcpPose().inverse() * world_.objectPose(target_)).translation();
      max_slip_ = std::max(max_slip_, (p - X_TCP_O_->translation()).norm());
    }
    if (now() > sc_.budgets.sim_time_s) {
      result_.outcome = EpisodeOutcome::kTimeout;
      return finish(false, "simulated time budget of " + std::to_string(sc_.budgets.sim_time_s) + " s exceeded");
    }
    // The wall clock is read every 100 steps: cheap, and precise enough for a budget.
    if (++steps_ % 100 == 0 &&
        std::chrono::duration<double>(Clock::now() - wall_start_).count() > sc_.budgets.wall_time_s) {
      result_.outcome = EpisodeOutcome::kTimeout;
      return finish(false, "wall-clock budget of " + std::to_string(sc_.budgets.wall_time_s) + " s exceeded");
    }
    return true;
  }

  sim::World& world_;
  sim::Controller& controller_;
  const sim::Scenario& sc_;
  int target_;
  EpisodeResult& result_;
  Clock::time_point wall_start_, stage_clock_;
  std::optional<Eigen::Isometry3d> X_TCP_O_;
  double max_slip_ = 0.0, control_ms_ = 0.0;
  long steps_ = 0;
};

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
    std::mt19937_64 noise_rng(cameraNoiseSeed(seed));
    result.frame = renderer.capture(world, 0, &noise_rng);
    result.has_frame = true;
    result.timings_ms["render"] = msSince(t);
  }

  const int target = instance.targetIndex();
  const sim::ObjectInstance& object = instance.objects[target];
  const Eigen::Vector3d initial_object = world.objectPose(target).translation();
  sim::Controller controller(*scene);
  Executor exec(world, controller, sc, target, result, wall_start);

  // Plan from the true pose.
  t = Clock::now();
  const ArmVector home = world.armQ();
  // The planner knows the objects as they are: that is the oracle's premise.
  const auto planning_scene = planner::compilePlanningScene(sc, instance.objects);
  const planner::CollisionChecker collision_checker(planning_scene);
  const planner::MotionPlanner free_space(collision_checker);
  const planner::RobotModel robot = planner::RobotModel::fromMujoco(*scene);
  const planner::CartesianPlanner lines(robot);
  const planner::CollisionChecker truth_checker(scene);
  const planner::MotionPlanner truth(truth_checker);
  std::string why;
  std::optional<PickPlan> plan;
  bool kinematically_feasible = false;  // some grasp had IK and clear straight-line segments
  // Straight from the base first; near the base the wrist does not fit behind a radial
  // approach, so turn the approach around the object.
  for (const double yaw_deg : {0.0, 30.0, -30.0, 60.0, -60.0, 90.0, -90.0}) {
    const GraspPose grasp =
        oracleSideGrasp(object, sc.robot.base_position, sc.table.height, yaw_deg * M_PI / 180);
    std::string why_this;
    plan = planOraclePick(free_space, collision_checker, lines, truth, grasp, home, target, sc,
                          seed, why_this, kinematically_feasible);
    if (plan) break;
    if (why.empty()) why = why_this;
  }
  result.timings_ms["plan"] = msSince(t);
  result.stages.push_back({"plan", plan.has_value(), 0.0, 0.0, plan ? "" : why});

  auto done = [&](bool ok) {
    if (ok) {
      const double lift = world.objectPose(target).translation().z() - initial_object.z();
      const double slip = exec.maxSlip();
      const sim::PadContacts pads = sim::padContacts(world, target);
      result.metrics["lift_height_m"] = lift;
      result.metrics["max_slip_m"] = slip;
      if (!pads.both()) {
        result.outcome = EpisodeOutcome::kDropped;
        result.message = "hold: '" + object.name + "' is no longer between both pads";
      } else if (slip > sc.success.max_slip || lift < sc.success.min_lift) {
        result.outcome = EpisodeOutcome::kSlipped;
        result.message = "hold: '" + object.name + "' moved " + std::to_string(slip * 1000) +
                         " mm in the gripper (limit " + std::to_string(sc.success.max_slip * 1000) +
                         " mm), lifted " + std::to_string(lift * 1000) + " mm";
      }
    }
    result.sim_time_s = world.data()->time;
    result.timings_ms["control"] = exec.controlMs();
    const mjModel* m = world.model();
    result.final_qpos.assign(world.data()->qpos, world.data()->qpos + m->nq);
    result.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
    result.timings_ms["total"] = result.wall_time_s * 1000;
    return result;
  };

  if (!plan) {
    result.outcome = kinematically_feasible ? EpisodeOutcome::kPlanningFailed : EpisodeOutcome::kIkFailed;
    result.message = "plan: " + why;
    return done(false);
  }
  // Free motion at half the limits, the moves near the object slower still.
  auto timed = [&](const std::vector<ArmVector>& path, double scale) {
    return planner::timeParameterize(path, robot, {.velocity_scale = scale, .acceleration_scale = scale});
  };
  const bool ok = exec.follow(timed(plan->transit, 0.5), "move_to_above_pregrasp") &&
                  exec.follow(timed(plan->descend, 0.3), "descend_to_pregrasp") &&
                  exec.follow(timed(plan->approach, 0.1), "approach") &&
                  exec.close("close") &&
                  exec.follow(timed(plan->lift, 0.1), "lift") &&
                  exec.hold(sc.task.hold, "hold");
  return done(ok);
}

nlohmann::json toJson(const EpisodeResult& r, bool with_timings) {
  nlohmann::json j;
  j["scenario"] = r.scenario;
  j["seed"] = r.seed;
  j["outcome"] = outcomeName(r.outcome);
  j["success"] = r.success();
  j["message"] = r.message;
  j["sim_time_s"] = r.sim_time_s;
  j["metrics"] = r.metrics;
  nlohmann::json stages = nlohmann::json::array();
  for (const StageReport& s : r.stages) {
    stages.push_back({{"name", s.name}, {"ok", s.ok}, {"start_s", s.start_s}, {"end_s", s.end_s},
                      {"comment", s.comment}});
  }
  j["stages"] = stages;
  if (with_timings) {
    j["wall_time_s"] = r.wall_time_s;
    j["timings_ms"] = r.timings_ms;
  }
  return j;
}

}  // namespace graspsim::runner
