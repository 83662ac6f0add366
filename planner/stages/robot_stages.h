// Robot stages for the task core (planner/task), after MoveIt Task Constructor's: they carry a
// RobotState (arm configuration + planning scene) from stage to stage and leave a Segment for
// execution in each SubTrajectory.
//
//   CurrentState -> Gripper(open) -> Connect -> [MoveRelativeBackward(approach) <- GraspIk
//     -> ModifyPlanningScene(attach, allow) -> Gripper(close) -> MoveRelative(lift)]
//
// Costs are in seconds of motion: each arm segment's time-parameterized duration plus
// kPathLengthCost per radian of joint-space path length (of two paths that take as long, the
// one that moves the joints less); a free-space motion (Connect, MoveTo) adds kClearanceCost *
// the fraction of kWantedClearance it lacks at its closest approach to an obstacle; a grasp
// adds kGraspScoreCost * (1 - score): a grasp scored 0.5 lower is worth one second more motion.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/cartesian_path.h"
#include "planner/collision_checker.h"
#include "planner/motion_planner.h"
#include "planner/planning_scene.h"
#include "planner/robot_model.h"
#include "planner/task/stage.h"
#include "planner/arm_ik.h"
#include "sim/trajectory.h"

namespace graspsim::planner::stages {

inline constexpr double kGraspScoreCost = 2.0;  // s of motion per unit of grasp score
inline constexpr double kPathLengthCost = 0.1;  // s per rad of joint-space path length
inline constexpr double kWantedClearance = 0.05;  // m from obstacles along free-space motion
inline constexpr double kClearanceCost = 1.0;     // s of motion for touching one

// The InterfaceState payload of robot stages.
struct RobotState {
  ArmVector q;  // one angle per arm joint
  PlanningScene scene;
  std::shared_ptr<const CollisionChecker> checker;  // of `scene`, shared while it is unchanged
  double grasp_width = 0.0;  // m, the target's width between the pads once grasped (0: none)
};

// A state over `scene`; builds its checker.
task::InterfaceState makeState(const ArmVector& q, PlanningScene scene, double grasp_width = 0.0);
// The same scene (and checker) at another configuration.
task::InterfaceState withQ(const RobotState& s, const ArmVector& q);
const RobotState& robotState(const task::InterfaceState& s);

// What one stage's SubTrajectory asks of execution.
struct Segment {
  enum class Kind {
    kArm,      // follow `trajectory`
    kGripper,  // open, or close with the scenario's grip force
    kScene,    // a planning-scene change only: nothing moves
  };
  Kind kind = Kind::kScene;
  std::vector<ArmVector> path;    // kArm: waypoints, start first
  sim::JointTrajectory trajectory;  // kArm
  bool close = false;             // kGripper
  // kGripper opening on a held object: where the planner put it (checked after release).
  std::optional<Eigen::Isometry3d> place_pose;
};

// Whether two states hold the same object the same way, or both hold nothing: what a connecting
// stage may join.
bool sameHold(const RobotState& a, const RobotState& b);

// Shared by the stages of one task: the planning robot and its solvers, the target object.
struct StageContext {
  StageContext(RobotModel robot_model, int target_object, uint64_t plan_seed);
  RobotModel robot;
  ArmIk ik;
  CartesianPlanner cartesian;
  int target = -1;   // planning-scene index of the object to grasp
  uint64_t seed = 1; // OMPL queries are seeded from it and a per-query counter
  uint64_t queries = 0;
  // Fractions of the velocity and acceleration limits: free motion, and near the object.
  double transit_speed = 0.5, contact_speed = 0.1;
  // Time-parameterizes `path` into `out` at `speed`; returns its duration and length cost.
  double motionCost(const std::vector<ArmVector>& path, double speed, sim::JointTrajectory& out) const;
  // kClearanceCost * (1 - the path's least clearance / kWantedClearance), at least 0; the
  // path is sampled every 0.05 rad of the largest joint motion.
  static double clearanceCost(const CollisionChecker& checker, const std::vector<ArmVector>& path);
};

// A generator of one given state (MTC's CurrentState / FixedState).
class FixedState : public task::Generator {
 public:
  FixedState(std::string name, task::InterfaceState state) : Generator(std::move(name)), state_(std::move(state)) {}

 protected:
  std::optional<task::SubTrajectory> spawn() override;
  void restart() override { spawned_ = false; }

 private:
  task::InterfaceState state_;
  bool spawned_ = false;
};

// Opens the gripper fully or closes it on the target (MTC's MoveTo a named hand pose).
class Gripper : public task::PropagatingForward {
 public:
  Gripper(std::string name, const StageContext& ctx, bool close) : PropagatingForward(std::move(name)), ctx_(ctx), close_(close) {}

 protected:
  std::vector<task::SubTrajectory> propagate(const task::InterfaceState& start) override;

 private:
  const StageContext& ctx_;
  bool close_;
};

// Changes the planning scene: attach / detach an object at the current TCP pose, allow or
// forbid collisions between two groups of bodies.
struct SceneChange {
  enum class Kind { kAttach, kDetach, kAllow, kForbid };
  Kind kind = Kind::kAllow;
  int object = -1;                // kAttach, kDetach
  std::vector<int> bodies_a, bodies_b;  // kAllow, kForbid
  std::string text;               // for comments: "allow fingers vs target"
};

class ModifyPlanningScene : public task::PropagatingForward {
 public:
  ModifyPlanningScene(std::string name, const StageContext& ctx, std::vector<SceneChange> changes)
      : PropagatingForward(std::move(name)), ctx_(ctx), changes_(std::move(changes)) {}

 protected:
  std::vector<task::SubTrajectory> propagate(const task::InterfaceState& start) override;

 private:
  const StageContext& ctx_;
  std::vector<SceneChange> changes_;
};

// A straight TCP motion along `direction` (world frame, or the TCP frame at the stage's own
// start) of at most max_distance, accepted when at least min_distance is achieved.
struct RelativeMotion {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  bool tcp_frame = false;
  double min_distance = 0.0, max_distance = 0.0;
};

class MoveRelative : public task::PropagatingForward {
 public:
  MoveRelative(std::string name, const StageContext& ctx, RelativeMotion motion)
      : PropagatingForward(std::move(name)), ctx_(ctx), motion_(motion) {}

 protected:
  std::vector<task::SubTrajectory> propagate(const task::InterfaceState& start) override;

 private:
  const StageContext& ctx_;
  RelativeMotion motion_;
};

// The same motion computed backward from the state it must end in (an approach that ends at a
// generated grasp): the line runs from the end state against `direction`, and is reversed.
class MoveRelativeBackward : public task::PropagatingBackward {
 public:
  MoveRelativeBackward(std::string name, const StageContext& ctx, RelativeMotion motion)
      : PropagatingBackward(std::move(name)), ctx_(ctx), motion_(motion) {}

 protected:
  std::vector<task::SubTrajectory> propagate(const task::InterfaceState& end) override;

 private:
  const StageContext& ctx_;
  RelativeMotion motion_;
};

// Free-space motion between two states with OMPL, in the scene of the `from` state. States are
// compatible when they hold the same object the same way (or nothing).
class Connect : public task::Connecting {
 public:
  Connect(std::string name, StageContext& ctx, PlannerOptions options)
      : Connecting(std::move(name)), ctx_(ctx), options_(std::move(options)) {}

 protected:
  task::SubTrajectory connect(const task::InterfaceState& from, const task::InterfaceState& to) override;
  bool compatible(const task::InterfaceState& from, const task::InterfaceState& to) const override;

 private:
  StageContext& ctx_;
  PlannerOptions options_;
};

// A grasp as perception proposes it, in the world frame (TCP z = approach, y = closing).
struct GraspOption {
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  double score = 0.0;  // [0, 1]
  double width = 0.0;  // m, the object's width between the pads
};

// MTC's ComputeIK over GenerateGrasps: for each grasp (best first), the collision-free IK
// solutions at the grasp pose in `scene` with the fingers allowed to touch the target, each a
// state. A grasp without one is a failure naming it ("no IK solution for grasp 3 of 24: ...").
class GraspIk : public task::Generator {
 public:
  GraspIk(std::string name, const StageContext& ctx, PlanningScene scene, ArmVector seed,
          std::vector<GraspOption> grasps, int max_ik_solutions = 8);

 protected:
  std::optional<task::SubTrajectory> spawn() override;
  void restart() override;

 private:
  const StageContext& ctx_;
  PlanningScene scene_;  // fingers allowed on the target
  std::shared_ptr<const CollisionChecker> checker_;
  ArmVector seed_;
  std::vector<GraspOption> grasps_;
  int max_ik_solutions_;
  std::size_t next_grasp_ = 0;
  std::vector<task::SubTrajectory> pending_;  // solutions of the current grasp not yet spawned
};

// MTC's ComputeIK over GeneratePlacePose. A generator cannot see how the object arriving from
// the pick is held, so it spawns states for every way it may be held: for each grasp (the
// object's pose in the TCP frame follows from the grasp pose and the perceived object) and
// each place pose of the object (best first), the collision-free IK solutions of the TCP pose
// that puts it there, in a scene where it is held that way and may touch the table. Connect
// joins only the states holding it the same way as the lift that ends the pick.
class PlaceIk : public task::Generator {
 public:
  PlaceIk(std::string name, const StageContext& ctx, PlanningScene scene, ArmVector seed,
          std::vector<GraspOption> grasps, std::vector<Eigen::Isometry3d> object_poses, int max_ik_solutions = 1);

 protected:
  std::optional<task::SubTrajectory> spawn() override;
  void restart() override;

 private:
  const StageContext& ctx_;
  PlanningScene scene_;
  ArmVector seed_;
  std::vector<GraspOption> grasps_;
  std::vector<Eigen::Isometry3d> object_poses_;
  int max_ik_solutions_;
  std::size_t next_ = 0;  // grasp * poses + pose
  std::vector<task::SubTrajectory> pending_;
};

// Moves to a goal with OMPL (joint interpolation first when it is free): a joint goal, or a TCP
// pose goal solved with the collision-free IK solutions nearest the start.
struct MoveGoal {
  std::optional<ArmVector> joints;
  std::optional<Eigen::Isometry3d> X_WT;
};

class MoveTo : public task::PropagatingForward {
 public:
  MoveTo(std::string name, StageContext& ctx, MoveGoal goal, PlannerOptions options)
      : PropagatingForward(std::move(name)), ctx_(ctx), goal_(std::move(goal)), options_(std::move(options)) {}

 protected:
  std::vector<task::SubTrajectory> propagate(const task::InterfaceState& start) override;

 private:
  task::SubTrajectory moveTo(const RobotState& s, const ArmVector* joints, const Eigen::Isometry3d* X_WT);
  StageContext& ctx_;
  MoveGoal goal_;
  PlannerOptions options_;
};

}  // namespace graspsim::planner::stages
