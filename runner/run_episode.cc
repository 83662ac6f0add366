#include "runner/run_episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>

#include "common/seeds.h"
#include "extensions/builtin.h"
#include "perception/pipeline.h"
#include "planner/cartesian_path.h"
#include "planner/motion_planner.h"
#include "planner/planning_scene.h"
#include "planner/robot_model.h"
#include "planner/stages/robot_stages.h"
#include "planner/time_parameterization.h"
#include "runner/executor.h"
#include "runner/look.h"
#include "runner/perception_score.h"
#include "runner/plugin_observers.h"
#include "runner/task_builder.h"
#include "runner/world_model.h"
#include "sim/camera.h"
#include "sim/controller.h"

namespace graspsim::runner {

namespace st = planner::stages;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::size_t kMaxSolutions = 3;  // complete plans ranked before executing the best

double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

nlohmann::json scoreSummary(const std::vector<st::GraspOption>& grasps) {
  std::vector<double> s;
  for (const auto& g : grasps) s.push_back(g.score);
  std::sort(s.begin(), s.end());
  if (s.empty()) return {{"count", 0}};
  return {{"count", s.size()}, {"min", s.front()}, {"median", s[s.size() / 2]}, {"max", s.back()}};
}

// The path ("pick/grasp pose IK") of the first generator (the grasp or place pose IK; the
// current state never fails) that failed every time: the plan died for want of IK there. Empty
// when there is none: then it is planning.
std::string ikFailurePath(const planner::task::StageReport& r, const std::string& prefix = "") {
  const std::string path = prefix.empty() ? r.name : prefix + "/" + r.name;
  if (r.kind == planner::task::StageKind::kGenerator && r.solutions == 0 && r.failures > 0) return path;
  for (const auto& c : r.children) {
    if (std::string p = ikFailurePath(c, path); !p.empty()) return p;
  }
  return "";
}

// Where every branch died: (path, first comment) of the leaf stages that failed, in tree order.
void collectFailures(const planner::task::StageReport& r, std::vector<std::pair<std::string, std::string>>& out,
                     const std::string& prefix = "") {
  const std::string path = prefix.empty() ? r.name : prefix + "/" + r.name;
  for (const auto& c : r.children) collectFailures(c, out, path);
  if (r.children.empty() && r.failures > 0 && !r.comments.empty()) out.emplace_back(path, r.comments.front());
}

// Why a plan found no solution: a timeout, a pose generator without IK solutions, or else no
// motion; the stage is where it died, the message the task status and the first comments.
FailureCause planFailure(planner::task::TaskStatus status, const planner::task::StageReport& report) {
  std::vector<std::pair<std::string, std::string>> why;
  collectFailures(report, why);
  FailureCause f;
  const std::string ik_path = ikFailurePath(report);
  if (status == planner::task::TaskStatus::kTimedOut) {
    f.reason = FailureReason::kPlanningTimeout;
  } else {
    f.reason = ik_path.empty() ? FailureReason::kNoMotionPlan : FailureReason::kNoIkSolution;
  }
  f.stage = !ik_path.empty() ? ik_path : why.empty() ? report.name : why.front().first;
  f.message = "task " + std::string(planner::task::toString(status));
  for (std::size_t i = 0; i < why.size() && i < 3; ++i) f.message += (i == 0 ? ": " : "; ") + why[i].second;
  return f;
}

// Executes a solution segment by segment, then judges it: the place (when the solution put the
// target down) or the pick after the hold (when it ends holding it).
SegmentResult execute(Executor& exec, const planner::task::SolutionSequence& solution, const scenario::TaskSpec& task) {
  std::optional<Eigen::Isometry3d> place;
  for (const planner::task::SubTrajectory& step : solution.steps) {
    const auto* segment = std::any_cast<st::Segment>(&step.trajectory);
    if (segment == nullptr || segment->kind == st::Segment::Kind::kScene) continue;
    SegmentResult failure;
    if (segment->kind == st::Segment::Kind::kArm) {
      failure = exec.follow(segment->trajectory, step.stage);
    } else if (segment->close) {
      failure = exec.close(step.stage);
    } else {
      if (segment->place_pose) place = segment->place_pose;
      failure = exec.open(step.stage);
    }
    if (failure) {
      failure->stage = step.stage_path.empty() ? step.stage : step.stage_path;
      return failure;
    }
  }
  if (place && task.place)
    return exec.checkPlaced(*place, task.place->tolerance, task.place->max_tilt_deg, "place check");
  if (exec.holding()) return exec.holdAndJudge(task.hold, "hold");
  return std::nullopt;
}

// What perception found and how far off the truth (the objects where they are now) it was.
nlohmann::json perceptionRecord(const Look& looked, const WorldModel& model, double colour_distance,
                                const sim::World& world) {
  scenario::SceneInstance now_true = world.scene().instance();
  for (std::size_t i = 0; i < now_true.objects.size(); ++i)
    now_true.objects[i].X_WO = world.objectPose(static_cast<int>(i));
  nlohmann::json errors = nlohmann::json::array();
  for (const GroundTruthError& e : groundTruthErrors(now_true, looked.seen.detections))
    errors.push_back(gtErrorJson(e));
  return {{"world_model", "perception"},
          {"robot_points_removed", looked.robot_points_removed},
          {"cameras", looked.cameras.size()},
          {"detections", looked.seen.detections.size()},
          {"clusters", looked.seen.clusters.size()},
          {"target_detection", model.target},
          {"target_colour_distance", colour_distance},
          {"grasp_scores", scoreSummary(model.grasps)},
          {"notes", looked.seen.notes},
          {"gt_errors", errors}};
}

// After a failed execution: open the gripper, rise 10 cm and go home, ignoring the target
// (wherever it went) but not the other obstacles. The failure of a segment that failed.
SegmentResult backOff(Executor& exec, sim::World& world, const planner::RobotModel& robot, planner::PlanningScene scene,
                      int target, const sim::ArmVector& home, uint64_t query_seed) {
  if (SegmentResult f = exec.open("back off: open gripper")) return f;
  scene.allowedCollisions().allow(scene.robotBodies(), {scene.objectBody(target)});
  const planner::CollisionChecker checker(scene);
  const planner::CartesianPlanner lines(robot);
  planner::CartesianPathOptions up_options;
  up_options.checker = &checker;
  Eigen::Isometry3d up = world.tcpPose();
  up.translation().z() += 0.10;
  const planner::CartesianPathResult rise = lines.plan(world.armQ(), up, up_options);
  if (rise.path.size() >= 2) {
    const auto t = planner::timeParameterize(rise.path, robot, {.velocity_scale = 0.2, .acceleration_scale = 0.2});
    if (SegmentResult f = exec.follow(t, "back off: rise")) return f;
  }
  planner::PlannerOptions options;
  options.seed = query_seed;
  const planner::PlanResult r = planner::MotionPlanner(checker).plan(world.armQ(), home, options);
  if (!r.ok()) return std::nullopt;  // look from where the arm is
  const auto t = planner::timeParameterize(r.path, robot, {.velocity_scale = 0.5, .acceleration_scale = 0.5});
  return exec.follow(t, "back off: home");
}

// An attempt's world model, or why the attempt ends without one.
struct AttemptWorld {
  WorldModel model;
  std::optional<FailureCause> failure;
  // The target was not seen: a new capture (new sensor noise) and a new RANSAC seed may find it.
  bool look_again = false;
};

// The look of an attempt and its world model: perception's or the truth's, without grasps.
struct Seen {
  Look look;
  WorldModel model;
  int detection = -1;  // the target's in look.found
};

Seen perceive(const scenario::Scenario& sc, uint64_t seed, int attempt, sim::Renderer& renderer,
              const sim::World& world, const sim::RgbdFrame& frame, EpisodeExtensions& extensions,
              EpisodeResult& result, AttemptWorld& out) {
  Seen seen;
  seen.look = look(lookFrames(renderer, world, sc, frame, seed, attempt, true), sc, seed, attempt, extensions);
  const auto target_spec = std::find_if(sc.objects.begin(), sc.objects.end(),
                                        [&](const scenario::ObjectSpec& o) { return o.name == sc.task.target; });
  double colour_distance = 0;
  seen.model = perceivedWorld(seen.look, target_spec->rgba, sc.table.height, colour_distance);
  seen.detection = seen.model.target;
  result.perception = perceptionRecord(seen.look, seen.model, colour_distance, world);
  if (seen.model.target < 0) {
    out.failure = FailureCause{FailureReason::kNoTargetDetected, "perceive",
                               seen.look.found.objects.empty()
                                   ? "no object detected"
                                   : "no detected object has the colour of '" + sc.task.target + "'"};
    out.look_again = true;
  }
  return seen;
}

// Attempt `attempt`'s look: capture number `attempt` (the first is `graspsim perceive`'s), then
// perceive it or read the truth, and the grasp generator's candidates for the target. Keeps the
// first frame and what it showed, and perception's record, in `result`, its time in the
// "perceive" timing.
AttemptWorld attemptWorld(const scenario::Scenario& sc, uint64_t seed, int attempt, const EpisodeOptions& options,
                          sim::Renderer& renderer, const sim::World& world, int target, EpisodeExtensions& extensions,
                          EpisodeResult& result) {
  const Clock::time_point t = Clock::now();
  const bool truth = options.world == WorldSource::kGroundTruth;
  const char* stage = truth ? "ground truth" : "perceive";
  std::mt19937_64 noise_rng(common::deriveSeed(seed, common::SeedStream::kCameraNoise, static_cast<uint64_t>(attempt)));
  const sim::RgbdFrame frame = renderer.capture(world, 0, truth ? nullptr : &noise_rng);
  if (attempt == 0) {
    result.frame = frame;
    result.has_frame = options.capture;
  }
  AttemptWorld out;
  std::vector<std::string> notes;  // the generator's, on the target's candidates
  try {
    Seen seen;
    if (truth) {
      seen.model = trueWorld(world, frame, sc, target, seen.look);
      seen.detection = 0;
    } else {
      seen = perceive(sc, seed, attempt, renderer, world, frame, extensions, result, out);
    }
    if (!out.failure) {
      const uint64_t grasp_seed =
          common::deriveSeed(seed, common::SeedStream::kGraspGenerator, static_cast<uint64_t>(attempt));
      const GraspQuery query{seen.look, seen.detection, seen.model.objects, scenario::basePose(sc.robot), grasp_seed};
      seen.model.grasps = graspsFor(extensions, query, notes);
    }
    if (truth) result.perception = {{"world_model", "ground_truth"}, {"grasp_scores", scoreSummary(seen.model.grasps)}};
    else if (!out.failure) result.perception["grasp_scores"] = scoreSummary(seen.model.grasps);
    if (attempt == 0 && options.capture && !truth) {
      result.first_seen = seen.look.seen;  // with the planner's grasps, for the overlay
      for (const st::GraspOption& g : seen.model.grasps)
        result.first_seen->grasps.candidates.push_back(asCandidate(g, seen.detection));
    }
    out.model = std::move(seen.model);
  } catch (const PluginFailure& e) {
    out.failure = FailureCause{e.reason(), stage, e.what()};
  }
  result.timings_ms["perceive"] += msSince(t);
  if (out.failure) return out;
  if (out.model.grasps.empty()) {
    // The built-in generator rejects candidates (a finger in a neighbour, an object too wide); another proposes.
    std::string why = extensions.generatorName() == graspsim::extensions::kBuiltinGraspGenerator
                          ? "every grasp candidate of the target was rejected"
                          : "the grasp generator '" + extensions.generatorName() + "' proposed no candidate";
    for (const std::string& n : notes) why += "; " + n;
    out.failure = FailureCause{FailureReason::kNoGraspCandidate, stage, why};
  }
  return out;
}

struct AttemptPlan {
  std::unique_ptr<planner::task::Task> task;  // what the solutions came from
  planner::task::TaskResult plan;
  std::optional<FailureCause> failure;  // no solution, or a plugin's stage at fault
};

// The task built from `in` and planned, its report in `result` and its status in `record`.
AttemptPlan planAttempt(const scenario::Scenario& sc, TaskInputs in, EpisodeResult& result, nlohmann::json& record) {
  AttemptPlan out;
  PluginStageFault fault;
  in.plugin_fault = &fault;
  try {
    out.task = buildTask(sc, in);
  } catch (const PluginFailure& e) {
    out.failure = FailureCause{e.reason(), "plan", e.what()};
    return out;
  }
  out.plan = out.task->plan(kMaxSolutions);
  const planner::task::StageReport report = out.task->report();
  result.task = report.toJson();
  result.task_text = report.toText();
  record["plan"] = planner::task::toString(out.plan.status);
  if (fault.message) {  // a plugin's stage threw or answered garbage: its bug, whatever else planned
    out.failure = FailureCause{FailureReason::kStageError, fault.stage, *fault.message};
  } else if (out.plan.solutions.empty()) {
    out.failure = planFailure(out.plan.status, report);
  }
  return out;
}

// Failures of the grasp itself, which another look and plan may avoid (a lift that fell short:
// another grasp may have a longer lift path). Not an overload: the load is the same on every
// attempt.
bool retryable(FailureReason r) {
  return r == FailureReason::kPadsMissed || r == FailureReason::kSlipped || r == FailureReason::kNotLifted ||
         r == FailureReason::kDropped || r == FailureReason::kNotPlaced;
}

// An episode whose grasp failed and whose retries failed too fails as its grasp did: what
// follows a drop (the fallen can out of reach: ik_failed) is its consequence, not its cause.
// The attempts keep every failure. Returns the attempt whose failure the episode reports.
std::size_t blameTheFirstGraspFailure(const std::optional<std::pair<std::size_t, FailureCause>>& first_grasp_failure,
                                      EpisodeResult& result) {
  const std::size_t last = result.attempts.size() - 1;
  if (!result.failure || !first_grasp_failure || result.failure->reason == first_grasp_failure->second.reason)
    return last;
  FailureCause cause = first_grasp_failure->second;
  cause.message += "; the retries ended " + std::string(outcomeName(result.outcome())) + ": " + result.message();
  result.failure = std::move(cause);
  return first_grasp_failure->first;
}

// One attempt, one story: each attempt keeps what the executor measured in it (its back-off
// included), and the episode's metrics are those of the attempt whose failure it reports (the
// last one's when it succeeded).
void keepAttemptMetrics(const std::vector<std::map<std::string, double>>& per_attempt, std::size_t reported,
                        EpisodeResult& result) {
  for (std::size_t i = 0; i < per_attempt.size(); ++i) result.attempts[i]["metrics"] = per_attempt[i];
  result.metrics = per_attempt[reported];
}

// The observer the executor reports to: the scenario's observers (made in `plugins`) in front of
// the episode's own, or the episode's own alone.
EpisodeObserver* observersOf(const scenario::Scenario& sc, int target, EpisodeObserver* own,
                             std::optional<PluginObservers>& plugins) {
  if (sc.observers.empty()) return own;
  std::vector<std::string> names;
  for (const scenario::ObserverSpec& o : sc.observers) names.push_back(o.name);
  return &plugins.emplace(names, target, own);
}

}  // namespace

EpisodeResult runEpisode(const scenario::Scenario& sc, uint64_t seed, const EpisodeOptions& options) {
  const Clock::time_point wall_start = Clock::now();
  EpisodeResult result;
  result.scenario = sc.file;
  result.seed = seed;
  result.attempts = nlohmann::json::array();

  if (sc.cameras.empty()) {
    throw std::invalid_argument(sc.file + ": error: 'cameras' is empty: an episode looks through the first camera");
  }
  EpisodeExtensions extensions(sc);  // fresh instances: nothing of another episode's
  const Clock::time_point build_start = Clock::now();
  const scenario::SceneInstance instance = scenario::sample(sc, seed);
  const auto scene = sim::Scene::compile(instance);
  result.model_notes = scene->notes();
  sim::World world(scene);
  sim::Renderer renderer(scene);
  result.timings_ms["build"] = msSince(build_start);

  const int target = instance.targetIndex();
  const sim::ArmVector home = world.armQ();
  sim::Controller controller(*scene);
  std::optional<PluginObservers> plugins;  // the scenario's observers, in front of the episode's own
  EpisodeObserver* observer = observersOf(sc, target, options.observer, plugins);
  Executor exec(world, controller, sc, target, wall_start, observer);
  if (observer) observer->started(world);
  if (options.fault_nan_step) exec.injectNanAtStep(*options.fault_nan_step);
  const planner::RobotModel robot = planner::RobotModel::fromMujoco(*scene);
  std::mt19937_64 place_rng(common::deriveSeed(seed, common::SeedStream::kPlaceYaw, 0));
  const double place_yaw = sc.task.place ? sc.task.place->yaw_deg.sample(place_rng) * std::numbers::pi / 180 : 0.0;

  // Of the first attempt that executed and failed, with its number.
  std::optional<std::pair<std::size_t, FailureCause>> first_grasp_failure;
  std::vector<std::map<std::string, double>> attempt_metrics;
  for (int attempt = 0; attempt <= sc.task.retries; ++attempt) {
    if (attempt > 0) attempt_metrics.push_back(exec.takeMetrics());  // the previous attempt's
    nlohmann::json record = {{"attempt", attempt}};
    const auto endAttempt = [&](std::optional<FailureCause> failure) {
      result.failure = std::move(failure);
      record["outcome"] = outcomeName(result.outcome());
      if (result.failure) record["failure"] = result.failure->toJson();
      result.attempts.push_back(record);
    };
    const AttemptWorld seen = attemptWorld(sc, seed, attempt, options, renderer, world, target, extensions, result);
    if (seen.failure) {
      endAttempt(seen.failure);
      if (seen.look_again && attempt < sc.task.retries) continue;
      break;
    }
    const WorldModel& model = seen.model;

    // --- plan
    const Clock::time_point t = Clock::now();
    const std::vector<scenario::ObjectInstance>& objects = model.objects;
    const int detected = model.target;
    planner::PlanningScene planning(sc, objects);
    st::StageContext ctx(robot, detected,
                         common::deriveSeed(seed, common::SeedStream::kTaskPlan, static_cast<uint64_t>(attempt)));
    TaskInputs in;
    in.context = &ctx;
    in.current = st::makeState(world.armQ(), planning);
    in.grasps = model.grasps;
    if (sc.task.place) {
      in.place_poses = placePoses(*sc.task.place, sc.table.height, objects[detected].height,
                                  objects[detected].X_WO.linear(), place_yaw);
    }
    const AttemptPlan planned = planAttempt(sc, std::move(in), result, record);
    result.timings_ms["plan"] += msSince(t);
    if (planned.failure) {
      endAttempt(planned.failure);
      break;
    }

    // --- execute the best solution, segment by segment
    const planner::task::SolutionSequence& best = planned.plan.solutions.front();
    record["cost"] = best.cost;
    SegmentResult failure = execute(exec, best, sc.task);
    const bool retry = failure && retryable(failure->reason) && attempt < sc.task.retries;
    if (failure && retryable(failure->reason) && !first_grasp_failure)
      first_grasp_failure.emplace(static_cast<std::size_t>(attempt), *failure);
    endAttempt(std::move(failure));
    if (!retry) break;
    // Try again: back off so that the arm does not hide the scene, then look and plan anew.
    // Its query is number 0 of the attempt's plan seed (the plan's own queries count from 1).
    if (SegmentResult f = backOff(exec, world, robot, planning, detected, home,
                                  common::deriveSeed(ctx.seed, common::SeedStream::kMotionQuery, 0))) {
      result.failure = std::move(f);
      break;
    }
  }
  attempt_metrics.push_back(exec.takeMetrics());
  keepAttemptMetrics(attempt_metrics, blameTheFirstGraspFailure(first_grasp_failure, result), result);
  finishEpisode(exec, world, wall_start, result);
  if (plugins) plugins->conclude(world, result);
  if (observer) observer->finished(result);
  return result;
}

}  // namespace graspsim::runner
