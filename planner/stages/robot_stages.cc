#include "planner/stages/robot_stages.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/seeds.h"
#include "planner/kinematics.h"
#include "planner/time_parameterization.h"
#include "planner/valid_ik.h"

namespace graspsim::planner::stages {

namespace {

std::string mm(double m) { return std::to_string(static_cast<int>(std::lround(m * 1000))) + " mm"; }

task::SubTrajectory scenePropagation(task::InterfaceState end, Segment segment) {
  task::SubTrajectory s;
  s.end = std::move(end);
  s.trajectory = std::move(segment);
  return s;
}

// The Cartesian line from `s` along `step` (world frame, its length the distance to go),
// checked in the state's scene.
CartesianPathResult line(const StageContext& ctx, const RobotState& s, const Eigen::Vector3d& step) {
  Eigen::Isometry3d goal = tcpPose(ctx.robot, s.q);
  goal.translation() += step;
  CartesianPathOptions options;
  options.checker = s.checker.get();
  return ctx.cartesian.plan(s.q, goal, options);
}

Eigen::Vector3d worldDirection(const StageContext& ctx, const RobotState& s, const RelativeMotion& m) {
  const Eigen::Vector3d d = m.direction.normalized();
  return m.tcp_frame ? Eigen::Vector3d(tcpPose(ctx.robot, s.q).linear() * d) : d;
}

std::string shortfall(const RelativeMotion& m, double achieved, const std::string& why) {
  std::string text = "moved ";
  text += mm(achieved);
  text += " of at least ";
  text += mm(m.min_distance);
  text += why.empty() ? std::string() : ": " + why;
  return text;
}

}  // namespace

task::InterfaceState makeState(const ArmVector& q, PlanningScene scene, double grasp_width) {
  auto checker = std::make_shared<const CollisionChecker>(scene);
  return task::InterfaceState(std::make_shared<const RobotState>(
      RobotState{q, std::move(scene), std::move(checker), grasp_width}));
}

task::InterfaceState withQ(const RobotState& s, const ArmVector& q) {
  auto copy = std::make_shared<RobotState>(s);
  copy->q = q;
  return task::InterfaceState(std::shared_ptr<const RobotState>(std::move(copy)));
}

const RobotState& robotState(const task::InterfaceState& s) {
  return *s.get<std::shared_ptr<const RobotState>>();
}

StageContext::StageContext(RobotModel robot_model, int target_object, uint64_t plan_seed)
    : robot(std::move(robot_model)),
      ik(robot, common::deriveSeed(plan_seed, common::SeedStream::kIkRestarts, 0)),
      cartesian(robot),
      target(target_object),
      seed(plan_seed) {}

double StageContext::motionCost(const std::vector<ArmVector>& path, double speed, sim::JointTrajectory& out) const {
  out = timeParameterize(path, robot, {.velocity_scale = speed, .acceleration_scale = speed});
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) length += (path[i + 1] - path[i]).norm();
  return out.duration() + kPathLengthCost * length;
}

double StageContext::clearanceCost(const CollisionChecker& checker, const std::vector<ArmVector>& path) {
  if (path.size() < 2) return 0.0;
  // The ends are given (a pre-grasp is near its object whatever the path): only what the path
  // adds counts, measured against the nearer end.
  const double wanted =
      std::min({kWantedClearance, checker.clearance(path.front(), kWantedClearance),
                checker.clearance(path.back(), kWantedClearance)});
  if (wanted <= 0) return 0.0;
  double least = wanted;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil((path[i + 1] - path[i]).cwiseAbs().maxCoeff() / 0.05)));
    for (int k = 0; k < n; ++k) {
      least = std::min(least, checker.clearance(path[i] + (path[i + 1] - path[i]) * (static_cast<double>(k) / n), least));
    }
  }
  return kClearanceCost * (1.0 - std::max(least, 0.0) / wanted);
}

// --- FixedState ------------------------------------------------------------------------------

std::optional<task::SubTrajectory> FixedState::spawn() {
  if (spawned_) return std::nullopt;
  spawned_ = true;
  task::SubTrajectory s;
  s.end = state_;
  s.trajectory = Segment{};
  return s;
}

// --- Gripper ---------------------------------------------------------------------------------

std::vector<task::SubTrajectory> Gripper::propagate(const task::InterfaceState& start) {
  const RobotState& s = robotState(start);
  PlanningScene scene = s.scene;
  Segment segment;
  segment.kind = Segment::Kind::kGripper;
  segment.close = close_;
  if (close_) {
    if (s.grasp_width <= 0) return {task::SubTrajectory::failure("closing without a grasp to close on")};
    scene.setGripperWidth(s.grasp_width);
  } else {
    scene.setGripperWidth(scene.model().maxGripperWidth());
    if (const auto& held = s.scene.attached()) {
      segment.place_pose = tcpPose(ctx_.robot, s.q) * held->X_TO;
    }
  }
  return {scenePropagation(makeState(s.q, std::move(scene), close_ ? s.grasp_width : 0.0), std::move(segment))};
}

// --- ModifyPlanningScene ---------------------------------------------------------------------

std::vector<task::SubTrajectory> ModifyPlanningScene::propagate(const task::InterfaceState& start) {
  const RobotState& s = robotState(start);
  PlanningScene scene = s.scene;
  const Eigen::Isometry3d X_WT = tcpPose(ctx_.robot, s.q);
  std::string done;
  for (const SceneChange& c : changes_) {
    switch (c.kind) {
      case SceneChange::Kind::kAttach:
        if (scene.attached()) return {task::SubTrajectory::failure(c.text + ": the gripper already holds an object")};
        scene.attach(c.object, X_WT.inverse() * scene.objectPose(c.object));
        break;
      case SceneChange::Kind::kDetach:
        if (!scene.attached() || scene.attached()->object != c.object) {
          return {task::SubTrajectory::failure(c.text + ": the gripper does not hold it")};
        }
        scene.detach(X_WT);
        break;
      case SceneChange::Kind::kAllow: scene.allowedCollisions().allow(c.bodies_a, c.bodies_b); break;
      case SceneChange::Kind::kForbid: scene.allowedCollisions().forbid(c.bodies_a, c.bodies_b); break;
    }
    if (!done.empty()) done += "; ";
    done += c.text;
  }
  task::SubTrajectory out = scenePropagation(makeState(s.q, std::move(scene), s.grasp_width), Segment{});
  out.comment = done;
  return {std::move(out)};
}

// --- MoveRelative ----------------------------------------------------------------------------

namespace {

// The line from `s` along the motion (backward: against it, then reversed so that it ends in
// `s`), as the stage's one solution or a failure saying how far it got.
task::SubTrajectory relativeMotion(const StageContext& ctx, const RobotState& s, const RelativeMotion& motion,
                                   bool backward) {
  const Eigen::Vector3d direction = worldDirection(ctx, s, motion) * (backward ? -1.0 : 1.0);
  const CartesianPathResult r = line(ctx, s, direction * motion.max_distance);
  const double achieved = r.fraction * motion.max_distance;
  if (r.path.size() < 2 || achieved < motion.min_distance - 1e-9) {
    return task::SubTrajectory::failure(shortfall(motion, achieved, r.comment));
  }
  Segment segment;
  segment.kind = Segment::Kind::kArm;
  segment.path = r.path;
  if (backward) std::reverse(segment.path.begin(), segment.path.end());
  task::SubTrajectory out;
  (backward ? out.start : out.end) = withQ(s, backward ? segment.path.front() : segment.path.back());
  out.cost = ctx.motionCost(segment.path, ctx.contact_speed, segment.trajectory);
  out.trajectory = std::move(segment);
  return out;
}

}  // namespace

std::vector<task::SubTrajectory> MoveRelative::propagate(const task::InterfaceState& start) {
  return {relativeMotion(ctx_, robotState(start), motion_, false)};
}

std::vector<task::SubTrajectory> MoveRelativeBackward::propagate(const task::InterfaceState& end) {
  return {relativeMotion(ctx_, robotState(end), motion_, true)};
}

// --- Connect ---------------------------------------------------------------------------------

task::SubTrajectory Connect::connect(const task::InterfaceState& from, const task::InterfaceState& to) {
  const RobotState& a = robotState(from);
  const RobotState& b = robotState(to);
  const MotionPlanner planner(*a.checker);
  PlannerOptions options = options_;
  options.seed = common::deriveSeed(ctx_.seed, common::SeedStream::kMotionQuery, ++ctx_.queries);
  const PlanResult r = planner.plan(a.q, b.q, options);
  if (!r.ok()) return task::SubTrajectory::failure(std::string(planStatusName(r.status)) + ": " + r.message);
  Segment segment;
  segment.kind = Segment::Kind::kArm;
  segment.path = r.path;
  task::SubTrajectory out;
  out.cost = ctx_.motionCost(segment.path, ctx_.transit_speed, segment.trajectory) +
             StageContext::clearanceCost(*a.checker, segment.path);
  out.trajectory = std::move(segment);
  return out;
}

bool Connect::compatible(const task::InterfaceState& from, const task::InterfaceState& to) const {
  return sameHold(robotState(from), robotState(to));
}

bool sameHold(const RobotState& from, const RobotState& to) {
  const auto& a = from.scene.attached();
  const auto& b = to.scene.attached();
  if (!a || !b) return !a && !b;
  // m and rad: the same grasp. The pick's hold comes from the FK of an IK solution (accepted
  // within 1e-6), PlaceIk's from the grasp pose; distinct grasps differ by millimetres.
  constexpr double kSameHold = 1e-4;
  return a->object == b->object && (a->X_TO.translation() - b->X_TO.translation()).norm() < kSameHold &&
         Eigen::AngleAxisd(a->X_TO.linear().transpose() * b->X_TO.linear()).angle() < kSameHold;
}

// --- GraspIk ---------------------------------------------------------------------------------

GraspIk::GraspIk(std::string name, const StageContext& ctx, PlanningScene scene, ArmVector seed,
                 std::vector<GraspOption> grasps, int max_ik_solutions)
    : Generator(std::move(name)), ctx_(ctx), scene_(std::move(scene)), seed_(std::move(seed)),
      grasps_(std::move(grasps)), max_ik_solutions_(max_ik_solutions) {
  scene_.allowedCollisions().allow(scene_.fingerBodies(), {scene_.objectBody(ctx_.target)});
  checker_ = std::make_shared<const CollisionChecker>(scene_);
}

void GraspIk::restart() {
  next_grasp_ = 0;
  pending_.clear();
}

std::optional<task::SubTrajectory> GraspIk::spawn() {
  while (pending_.empty()) {
    if (next_grasp_ >= grasps_.size()) return std::nullopt;
    const std::size_t index = next_grasp_++;
    const GraspOption& g = grasps_[index];
    const ValidIkResult ik = validIkSolutions(ctx_.ik, *checker_, g.X_WT, seed_);
    std::string label = "grasp ";
    label += std::to_string(index + 1);
    label += " of ";
    label += std::to_string(grasps_.size());
    if (!ik.ok()) return task::SubTrajectory::failure("no IK solution for " + label + ": " + ik.comment);
    const int n = std::min<int>(max_ik_solutions_, static_cast<int>(ik.solutions.size()));
    for (int k = n - 1; k >= 0; --k) {  // pending_ is popped from the back: nearest first
      task::SubTrajectory s;
      s.end = task::InterfaceState(
          std::make_shared<const RobotState>(RobotState{ik.solutions[k], scene_, checker_, g.width}));
      s.cost = kGraspScoreCost * (1.0 - g.score);
      s.comment = label + ", score " + std::to_string(g.score).substr(0, 4) + ", IK solution " + std::to_string(k + 1);
      s.trajectory = Segment{};
      pending_.push_back(std::move(s));
    }
  }
  task::SubTrajectory next = std::move(pending_.back());
  pending_.pop_back();
  return next;
}

// --- MoveTo ----------------------------------------------------------------------------------

task::SubTrajectory MoveTo::moveTo(const RobotState& s, const ArmVector* joints, const Eigen::Isometry3d* X_WT) {
  const MotionPlanner planner(*s.checker);
  PlannerOptions options = options_;
  options.seed = common::deriveSeed(ctx_.seed, common::SeedStream::kMotionQuery, ++ctx_.queries);
  PlanResult r;
  if (joints != nullptr) {
    r = planner.interpolate(s.q, *joints);  // short free moves need no search
    if (r.status == PlanStatus::kPathInCollision) r = planner.plan(s.q, *joints, options);
  } else {
    r = planner.planToPose(s.q, *X_WT, ctx_.ik, options);
  }
  if (!r.ok()) return task::SubTrajectory::failure(std::string(planStatusName(r.status)) + ": " + r.message);
  Segment segment;
  segment.kind = Segment::Kind::kArm;
  segment.path = r.path;
  task::SubTrajectory out;
  out.end = withQ(s, r.path.back());
  out.cost = ctx_.motionCost(segment.path, ctx_.transit_speed, segment.trajectory) +
             StageContext::clearanceCost(*s.checker, segment.path);
  out.trajectory = std::move(segment);
  return out;
}

std::vector<task::SubTrajectory> MoveTo::propagate(const task::InterfaceState& start) {
  const RobotState& s = robotState(start);
  if (goal_.joints) return {moveTo(s, &*goal_.joints, nullptr)};
  if (goal_.X_WT) return {moveTo(s, nullptr, &*goal_.X_WT)};
  return {task::SubTrajectory::failure("no goal")};
}

// --- PlaceIk ---------------------------------------------------------------------------------

PlaceIk::PlaceIk(std::string name, const StageContext& ctx, PlanningScene scene, ArmVector seed,
                 std::vector<GraspOption> grasps, std::vector<Eigen::Isometry3d> object_poses, int max_ik_solutions)
    : Generator(std::move(name)), ctx_(ctx), scene_(std::move(scene)), seed_(std::move(seed)),
      grasps_(std::move(grasps)), object_poses_(std::move(object_poses)), max_ik_solutions_(max_ik_solutions) {
  const int target = ctx_.target;
  scene_.allowedCollisions().allow(scene_.fingerBodies(), {scene_.objectBody(target)});
  scene_.allowedCollisions().allow(scene_.objectBody(target), scene_.tableBody());
}

void PlaceIk::restart() {
  next_ = 0;
  pending_.clear();
}

std::optional<task::SubTrajectory> PlaceIk::spawn() {
  while (pending_.empty()) {
    if (object_poses_.empty() || next_ >= grasps_.size() * object_poses_.size()) return std::nullopt;
    const std::size_t index = next_++;
    const GraspOption& g = grasps_[index / object_poses_.size()];
    const std::size_t pose = index % object_poses_.size();
    PlanningScene held = scene_;
    const Eigen::Isometry3d X_TO = g.X_WT.inverse() * scene_.objectPose(ctx_.target);
    held.attach(ctx_.target, X_TO);
    held.setGripperWidth(g.width);
    const auto checker = std::make_shared<const CollisionChecker>(held);
    const ValidIkResult ik = validIkSolutions(ctx_.ik, *checker, object_poses_[pose] * X_TO.inverse(), seed_);
    std::string label = "place pose ";
    label += std::to_string(pose + 1);
    label += " of ";
    label += std::to_string(object_poses_.size());
    label += " holding grasp ";
    label += std::to_string(index / object_poses_.size() + 1);
    if (!ik.ok()) return task::SubTrajectory::failure("no IK solution for " + label + ": " + ik.comment);
    const int n = std::min<int>(max_ik_solutions_, static_cast<int>(ik.solutions.size()));
    for (int k = n - 1; k >= 0; --k) {  // popped from the back: nearest first
      task::SubTrajectory s;
      s.end = task::InterfaceState(std::make_shared<const RobotState>(RobotState{ik.solutions[k], held, checker, g.width}));
      s.comment = label;
      s.trajectory = Segment{};
      pending_.push_back(std::move(s));
    }
  }
  task::SubTrajectory next = std::move(pending_.back());
  pending_.pop_back();
  return next;
}

}  // namespace graspsim::planner::stages
