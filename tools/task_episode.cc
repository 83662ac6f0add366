#include "tools/task_episode.h"

#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <random>

#include "perception/clustering.h"
#include "perception/pipeline.h"
#include "planner/cartesian_path.h"
#include "planner/motion_planner.h"
#include "planner/planning_scene.h"
#include "planner/time_parameterization.h"
#include "planner/robot_model.h"
#include "planner/stages/robot_stages.h"
#include "sim/camera.h"
#include "sim/controller.h"
#include "sim/self_filter.h"
#include "tools/executor.h"
#include "tools/perceive.h"
#include "tools/task_builder.h"

namespace graspsim::runner {

namespace st = planner::stages;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::size_t kMaxSolutions = 3;     // complete plans ranked before executing the best
constexpr std::size_t kMaxGrasps = 24;       // best perception candidates handed to the planner
constexpr double kMaxTargetColourDistance = 0.12;  // chromaticity, see matchTarget

double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

Eigen::Vector3d chromaticity(double r, double g, double b) {
  const double sum = std::max(r + g + b, 1e-9);
  return Eigen::Vector3d(r, g, b) / sum;
}

// The detected cylinder that is the target: the one whose points have the target's colour
// (chromaticity, which shading scales away). -1 when none is close enough.
int matchTarget(const perception::PointCloud& cloud, const std::vector<perception::Cylinder>& cylinders,
                const std::array<float, 4>& rgba, double& distance) {
  const Eigen::Vector3d want = chromaticity(rgba[0], rgba[1], rgba[2]);
  int best = -1;
  distance = INFINITY;
  if (cloud.colors.size() != cloud.points.size()) return -1;  // a depth-only cloud
  for (std::size_t c = 0; c < cylinders.size(); ++c) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int i : cylinders[c].inliers) {
      const auto& rgb = cloud.colors[static_cast<std::size_t>(i)];
      sum += Eigen::Vector3d(rgb[0], rgb[1], rgb[2]);
    }
    const double d = (chromaticity(sum.x(), sum.y(), sum.z()) - want).norm();
    if (d < distance) {
      distance = d;
      best = static_cast<int>(c);
    }
  }
  return distance <= kMaxTargetColourDistance ? best : -1;
}

// The box from the table up around some cloud points, aligned with their principal axes in the
// table plane: a yawed box's world-aligned bound would reach up to 41% further out and block
// grasps next to it.
sim::ObjectInstance boxAround(const perception::PointCloud& cloud, const std::vector<int>& points,
                              double table_height, std::string name) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (int i : points) mean += cloud.points[static_cast<std::size_t>(i)].head<2>().cast<double>();
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int i : points) {
    const Eigen::Vector2d d = cloud.points[static_cast<std::size_t>(i)].head<2>().cast<double>() - mean;
    cov += d * d.transpose();
  }
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  R.topLeftCorner<2, 2>() = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov).eigenvectors();
  if (R.determinant() < 0) R.col(1) = -R.col(1);
  Eigen::AlignedBox3d box;  // in the box frame
  for (int i : points) box.extend(R.transpose() * cloud.points[static_cast<std::size_t>(i)].cast<double>());
  box.min().z() = table_height;
  sim::ObjectInstance o;
  o.name = std::move(name);
  o.shape = sim::ShapeKind::kBox;
  o.size = box.sizes().cwiseMax(0.01);
  o.height = o.size.z();
  o.X_WO.linear() = R;
  o.X_WO.translation() = R * box.center();
  return o;
}

// Points of a cylinder's cluster that the cylinder does not explain: a neighbour that touched
// it in the image and was clustered with it.
std::vector<int> unexplained(const perception::PointCloud& cloud, const std::vector<int>& cluster,
                             const perception::Cylinder& c) {
  constexpr float kSurfaceBand = 0.015f;  // m beyond the radius and the extent
  std::vector<int> rest;
  for (int i : cluster) {
    const Eigen::Vector3f d = cloud.points[static_cast<std::size_t>(i)] - c.center;
    const float along = d.dot(c.axis);
    const float radial = (d - along * c.axis).norm();
    if (radial > c.radius + kSurfaceBand || std::abs(along) > 0.5f * c.height + kSurfaceBand) rest.push_back(i);
  }
  return rest;
}

// What the planner knows: each detected cylinder, every other cluster as the box that bounds
// it, and what a cylinder's cluster holds beside the cylinder as a box too. Names are the
// detections', never the scenario's.
std::vector<sim::ObjectInstance> perceivedObjects(const perception::PointCloud& cloud,
                                                  const perception::PerceptionResult& p, double table_height) {
  constexpr int kMinObstaclePoints = 50;
  std::vector<sim::ObjectInstance> objects;
  for (std::size_t c = 0; c < p.cylinders.size(); ++c) {
    const perception::Cylinder& cyl = p.cylinders[c];
    sim::ObjectInstance o;
    o.name = "cylinder_" + std::to_string(c);
    o.shape = sim::ShapeKind::kCylinder;
    o.radius = cyl.radius;
    o.height = cyl.height;
    o.X_WO.translation() = cyl.center.cast<double>();
    o.X_WO.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), cyl.axis.cast<double>()).toRotationMatrix();
    objects.push_back(o);
  }
  for (std::size_t c = 0; c < p.cylinders.size(); ++c) {
    // Each group of them apart: one box around points on both sides would cover the cylinder.
    perception::ClusterOptions groups;
    groups.min_size = kMinObstaclePoints;
    const std::vector<std::vector<int>> rest = perception::euclideanClusters(
        cloud, unexplained(cloud, p.clusters[static_cast<std::size_t>(p.cylinder_cluster[c])], p.cylinders[c]), groups);
    for (std::size_t k = 0; k < rest.size(); ++k) {
      objects.push_back(boxAround(cloud, rest[k], table_height, "beside_cylinder_" + std::to_string(c) + "_" + std::to_string(k)));
    }
  }
  for (std::size_t k = 0; k < p.clusters.size(); ++k) {
    if (std::find(p.cylinder_cluster.begin(), p.cylinder_cluster.end(), static_cast<int>(k)) == p.cylinder_cluster.end()) {
      objects.push_back(boxAround(cloud, p.clusters[k], table_height, "cluster_" + std::to_string(k)));
    }
  }
  return objects;
}

// The target's candidates, best first; the width between the pads once closed is the
// detected diameter.
std::vector<st::GraspOption> graspsFor(const perception::PerceptionResult& seen, int cylinder) {
  const perception::GraspPlan& plan = seen.grasps;
  std::vector<st::GraspOption> out;
  for (const perception::GraspCandidate& g : plan.candidates) {
    if (g.cylinder != cylinder || out.size() >= kMaxGrasps) continue;
    st::GraspOption o;
    o.X_W_TCP.translation() = g.position.cast<double>();
    o.X_W_TCP.linear() = g.orientation.cast<double>().toRotationMatrix();
    o.score = g.score;
    o.width = 2.0 * seen.cylinders[static_cast<std::size_t>(cylinder)].radius;
    out.push_back(o);
  }
  return out;
}

nlohmann::json scoreSummary(const std::vector<st::GraspOption>& grasps) {
  std::vector<double> s;
  for (const auto& g : grasps) s.push_back(g.score);
  std::sort(s.begin(), s.end());
  if (s.empty()) return {{"count", 0}};
  return {{"count", s.size()}, {"min", s.front()}, {"median", s[s.size() / 2]}, {"max", s.back()}};
}

// Whether the plan died for want of IK: a generator (the grasp or place pose IK; the current
// state never fails) that failed every time. Anything else is planning.
bool ikWasTheProblem(const planner::task::StageReport& r) {
  if (r.type == "Generator" && r.solutions == 0 && r.failures > 0) return true;
  for (const auto& c : r.children) {
    if (ikWasTheProblem(c)) return true;
  }
  return false;
}

// Where every branch died: the comments of the stages that failed, deepest first.
void collectFailures(const planner::task::StageReport& r, std::vector<std::string>& out) {
  for (const auto& c : r.children) collectFailures(c, out);
  if (r.children.empty() && r.failures > 0 && !r.comments.empty()) out.push_back(r.comments.front());
}

// After a failed execution: open the gripper, rise 10 cm and go home, ignoring the target
// (wherever it went) but not the other obstacles. False, with the outcome set, when that fails.
bool backOff(Executor& exec, sim::World& world, const planner::RobotModel& robot,
             planner::PlanningScene scene, int target, const sim::ArmVector& home) {
  if (!exec.open("back off: open gripper")) return false;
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
    if (!exec.follow(t, "back off: rise")) return false;
  }
  const planner::PlanResult r = planner::MotionPlanner(checker).plan(world.armQ(), home, {});
  if (!r.ok()) return true;  // look from where the arm is
  const auto t = planner::timeParameterize(r.path, robot, {.velocity_scale = 0.5, .acceleration_scale = 0.5});
  return exec.follow(t, "back off: home");
}

bool retryable(EpisodeOutcome o) {
  return o == EpisodeOutcome::kMissedGrasp || o == EpisodeOutcome::kSlipped || o == EpisodeOutcome::kDropped ||
         o == EpisodeOutcome::kPlaceFailed;
}

}  // namespace

EpisodeResult runTaskEpisode(const sim::Scenario& sc, uint64_t seed, const EpisodeOptions& options) {
  const Clock::time_point wall_start = Clock::now();
  EpisodeResult result;
  result.scenario = sc.file;
  result.seed = seed;
  result.attempts = nlohmann::json::array();

  if (sc.cameras.empty()) {
    throw std::invalid_argument(sc.file + ": error: 'cameras' is empty: the stage machine perceives through the first camera");
  }
  Clock::time_point t = Clock::now();
  const sim::SceneInstance instance = sim::sample(sc, seed);
  const auto scene = sim::Scene::compile(instance);
  sim::World world(scene);
  sim::Renderer renderer(scene);
  result.timings_ms["build"] = msSince(t);

  const int target = instance.targetIndex();
  const sim::ObjectSpec* target_spec = nullptr;
  for (const sim::ObjectSpec& o : sc.objects) {
    if (o.name == sc.task.target) target_spec = &o;
  }
  const sim::ArmVector home = world.armQ();
  sim::Controller controller(*scene);
  Executor exec(world, controller, sc, target, result, wall_start);
  const planner::RobotModel robot = planner::RobotModel::fromMujoco(*scene);
  std::mt19937_64 noise_rng(cameraNoiseSeed(seed));
  std::mt19937_64 place_rng(seed ^ 0x5bd1e995ULL);
  const double place_yaw = sc.task.place ? sc.task.place->yaw_deg.sample(place_rng) * M_PI / 180 : 0.0;

  auto finish = [&]() {
    result.sim_time_s = world.data()->time;
    result.timings_ms["control"] = exec.controlMs();
    result.final_qpos.assign(world.data()->qpos, world.data()->qpos + world.model()->nq);
    result.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
    return result;
  };

  for (int attempt = 0; attempt <= sc.task.retries; ++attempt) {
    nlohmann::json record = {{"attempt", attempt}};
    // --- perceive
    t = Clock::now();
    const sim::RgbdFrame frame = renderer.capture(world, 0, &noise_rng);
    if (attempt == 0) {
      result.frame = frame;
      result.has_frame = options.capture;
    }
    perception::PointCloud cloud = cloudOf(frame);
    const int self_points = sim::removeRobotPoints(world, cloud.points);
    // Attempt 0 draws like `graspsim perceive` with the same seed; later looks mix in the attempt,
    // so that they do not repeat another seed's first look.
    std::mt19937_64 rng(attempt == 0 ? seed : seed * 0x9e3779b97f4a7c15ULL + static_cast<uint64_t>(attempt));
    const perception::PerceptionResult seen =
        perception::runPipeline(cloud, worldFrameOptions(sc.table, frame.X_WC), rng);
    result.timings_ms["perceive"] += msSince(t);
    sim::SceneInstance now_true = instance;  // the truth now, to score perception
    for (std::size_t i = 0; i < now_true.objects.size(); ++i) now_true.objects[i].X_WO = world.objectPose(static_cast<int>(i));
    double colour_distance = 0;
    const int detected = matchTarget(cloud, seen.cylinders, target_spec->rgba, colour_distance);
    const std::vector<st::GraspOption> grasps = detected >= 0 ? graspsFor(seen, detected) : std::vector<st::GraspOption>{};
    nlohmann::json perceived = {{"robot_points_removed", self_points},
                                {"cylinders", seen.cylinders.size()},
                                {"clusters", seen.clusters.size()},
                                {"target_detection", detected},
                                {"target_colour_distance", colour_distance},
                                {"grasp_scores", scoreSummary(grasps)},
                                {"notes", seen.notes}};
    nlohmann::json errors = nlohmann::json::array();
    for (const GroundTruthError& e : groundTruthErrors(now_true, seen.cylinders)) errors.push_back(gtErrorJson(e));
    perceived["gt_errors"] = errors;
    result.perception = perceived;
    if (detected < 0) {
      result.outcome = EpisodeOutcome::kPerceptionMiss;
      result.message = seen.cylinders.empty() ? "perception: no cylinder detected"
                                              : "perception: no detected cylinder has the colour of '" + sc.task.target + "'";
      record["outcome"] = outcomeName(result.outcome);
      result.attempts.push_back(record);
      if (attempt == sc.task.retries) break;
      // Look again: a new capture (new sensor noise) and a new RANSAC seed may find it.
      result.outcome = EpisodeOutcome::kSuccess;
      result.message.clear();
      continue;
    }
    if (grasps.empty()) {
      result.outcome = EpisodeOutcome::kNoGrasp;
      result.message = "perception: every grasp candidate of the target was rejected";
      for (const std::string& r : seen.grasps.rejections) result.message += "; " + r;
      record["outcome"] = outcomeName(result.outcome);
      result.attempts.push_back(record);
      break;
    }

    // --- plan
    t = Clock::now();
    const std::vector<sim::ObjectInstance> objects = perceivedObjects(cloud, seen, sc.table.height);
    planner::PlanningScene planning(sc, objects);
    st::StageContext ctx(robot, detected, seed * 7919 + static_cast<uint64_t>(attempt));
    TaskInputs in;
    in.context = &ctx;
    in.current = st::makeState(world.armQ(), planning);
    in.grasps = grasps;
    if (sc.task.place) {
      in.place_poses = placePoses(*sc.task.place, sc.table.height, objects[detected].height,
                                  objects[detected].X_WO.linear(), place_yaw);
    }
    std::unique_ptr<planner::task::Task> task = buildTask(sc, in);
    const planner::task::PlanResult plan = task->plan(kMaxSolutions);
    const planner::task::StageReport report = task->report();
    result.task = report.toJson();
    result.task_text = report.toText();
    result.timings_ms["plan"] += msSince(t);
    record["plan"] = planner::task::toString(plan.status);
    if (plan.solutions.empty()) {
      std::vector<std::string> why;
      collectFailures(report, why);
      result.outcome = ikWasTheProblem(report) && plan.status == planner::task::PlanStatus::failed
                           ? EpisodeOutcome::kIkFailed
                           : EpisodeOutcome::kPlanningFailed;
      result.message = "task " + std::string(planner::task::toString(plan.status));
      for (std::size_t i = 0; i < why.size() && i < 3; ++i) result.message += (i == 0 ? ": " : "; ") + why[i];
      record["outcome"] = outcomeName(result.outcome);
      result.attempts.push_back(record);
      break;
    }

    // --- execute the best solution, segment by segment
    const planner::task::SolutionSequence& best = plan.solutions.front();
    record["cost"] = best.cost;
    std::optional<Eigen::Isometry3d> place;
    bool ok = true;
    for (const planner::task::SubTrajectory& step : best.steps) {
      const auto* segment = std::any_cast<st::Segment>(&step.trajectory);
      if (segment == nullptr || segment->kind == st::Segment::Kind::kScene) continue;
      if (segment->kind == st::Segment::Kind::kArm) {
        ok = exec.follow(segment->trajectory, step.stage);
      } else if (segment->close) {
        ok = exec.close(step.stage);
      } else {
        if (segment->place_pose) place = segment->place_pose;
        ok = exec.open(step.stage);
      }
      if (!ok) break;
    }
    if (ok && place && sc.task.place) {
      ok = exec.checkPlaced(*place, sc.task.place->tolerance, sc.task.place->max_tilt_deg, "place check");
    } else if (ok && exec.holding()) {
      ok = exec.hold(sc.task.hold, "hold");
      if (ok) {
        const double lift = world.objectPose(target).translation().z() - exec.graspHeight();
        result.metrics["lift_height_m"] = lift;
        result.metrics["max_slip_m"] = exec.maxSlip();
        if (exec.maxSlip() > sc.success.max_slip || lift < sc.success.min_lift) {
          result.outcome = EpisodeOutcome::kSlipped;
          result.message = "hold: '" + sc.task.target + "' lifted " + std::to_string(lift * 1000) + " mm, slipped " +
                           std::to_string(exec.maxSlip() * 1000) + " mm";
          ok = false;
        }
      }
    }
    record["outcome"] = outcomeName(result.outcome);
    if (!ok) record["message"] = result.message;
    result.attempts.push_back(record);
    if (ok || !retryable(result.outcome) || attempt == sc.task.retries) break;
    // Try again: back off so that the arm does not hide the scene, then look and plan anew.
    result.outcome = EpisodeOutcome::kSuccess;
    result.message.clear();
    if (!backOff(exec, world, robot, planning, detected, home)) break;
  }
  return finish();
}

}  // namespace graspsim::runner
