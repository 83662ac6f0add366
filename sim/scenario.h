// Scenario: the validated, immutable description of a grasping experiment, parsed from YAML,
// and SceneInstance: one concrete draw of it for a given seed.
//
//   Scenario s = loadScenario("scenarios/pick_cylinder.yaml");   // throws ScenarioError
//   SceneInstance inst = sample(s, seed);                         // throws SampleError
//
// Lengths are metres, angles in the YAML are degrees (keys end in _deg), masses kg, forces N,
// times seconds. The world frame has z up; the table top is the plane z = table.height.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace graspsim::sim {

// Where a value came from in its file (1-based line and column), for diagnostics.
struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;  // "file:line:column"
};

// A scalar that is either fixed or drawn once per episode.
//   YAML: 0.03 | {uniform: [lo, hi]} | {normal: [mean, sigma]}
struct Distribution {
  enum class Kind { kFixed, kUniform, kNormal };
  Kind kind = Kind::kFixed;
  double a = 0.0;  // fixed value | lo | mean
  double b = 0.0;  // (unused)    | hi | sigma
  SourceLoc loc;

  static Distribution fixed(double v) { return {Kind::kFixed, v, 0.0, {}}; }
  double sample(std::mt19937_64& rng) const;
  // Bounds of the support used by validation; a normal's is mean +- 3 sigma.
  double lo() const;
  double hi() const;
};

struct CameraNoise {
  double depth_sigma = 0.0;  // std. dev. of additive Gaussian depth noise, m (0: off)
  double dropout = 0.0;      // fraction of pixels whose depth is lost (set to 0), [0, 1)
};

enum class ShapeKind { kCylinder, kBox, kMesh };
const char* shapeName(ShapeKind shape);  // "cylinder", "box", "mesh"

struct ObjectMesh;  // sim/object_mesh.h

struct ObjectSpec {
  std::string name;
  ShapeKind shape = ShapeKind::kCylinder;
  Distribution radius;                 // cylinder, m
  // z extent, m: given for a cylinder and a box; a mesh's follows from its file and scale
  Distribution height;
  std::array<Distribution, 2> size_xy; // box x and y extent, m
  // mesh: its geometry (read and checked at load) and a uniform scale from file units to metres
  std::shared_ptr<const ObjectMesh> mesh;
  std::vector<std::string> mesh_files;  // mesh: its file, then its collision parts (absolute)
  Distribution scale = Distribution::fixed(1.0);
  Distribution mass;                   // kg; a mesh's may instead come from `density`
  std::optional<Distribution> density; // mesh, kg/m^3: mass = density x the solid's volume
  Distribution friction;               // sliding friction of its contacts with the pads and the table
  std::array<Distribution, 2> xy;      // position of the base centre on the table top, world m
  Distribution yaw_deg;                // rotation about world z
  std::array<float, 4> rgba{0.8f, 0.2f, 0.2f, 1.0f};
  // `count: [lo, hi]` (1 <= lo <= hi): the number of copies is drawn uniformly in [lo, hi]
  // per episode and the copies are named name_1 .. name_n. Absent: one object named `name`.
  std::optional<std::array<int, 2>> count;
  SourceLoc loc;
};

struct CameraSpec {
  std::string name;
  int width = 640, height = 480;
  double fovy_deg = 58.0;                    // vertical field of view
  std::array<Distribution, 3> position;      // world, m
  // Exactly one of look_at / quaternion is set. quaternion (w, x, y, z) is the orientation of
  // the optical frame (x right, y down, z forward) in the world.
  std::optional<std::array<Distribution, 3>> look_at;
  std::optional<Eigen::Quaterniond> quaternion;
  double near = 0.05, far = 5.0;             // clipping planes, m
  bool shadows = false;                      // off by default for perception cameras
  CameraNoise noise;
  SourceLoc loc;
};

// A frame on the robot: a site of the model, or a body and an offset in it (graspsim adds a
// site there when it loads the model).
struct RobotFrame {
  std::string site;  // empty when given as a body
  std::string body;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // in the body, m
};

// The arm has as many joints as robot.names.joints names: six, or seven for a redundant arm.
constexpr int kMinArmDof = 6;
constexpr int kMaxArmDof = 7;

// The parts of the robot model graspsim drives and checks, by their names in the model
// (robot.names; every default is the bundled model's name).
struct RobotNames {
  // The arm's joints from the base out, six or seven (their count is the arm's), and their
  // actuators in the same order.
  std::vector<std::string> joints = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                     "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  std::vector<std::string> actuators = {"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"};
  std::string base = "base_link";  // the body the scenario's base pose moves
  RobotFrame flange{"flange", "", Eigen::Vector3d::Zero()};
  RobotFrame tcp{"tcp", "", Eigen::Vector3d::Zero()};
  std::string gripper_body = "gripper_base";
  std::array<std::string, 2> finger_joints = {"finger_left_joint", "finger_right_joint"};
  std::array<std::string, 2> finger_bodies = {"finger_left", "finger_right"};
  std::array<std::string, 2> pads = {"finger_left_pad", "finger_right_pad"};
  std::string gripper_actuator = "gripper";
  // Where each name was given ('robot.names.joints[2]' -> its YAML place); a name not listed
  // is a default, reported at the robot section.
  std::map<std::string, SourceLoc> locs;
};

struct RobotSpec {
  std::string model;                   // absolute path to the MJCF or URDF, resolved and checked at load
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();  // world, m
  double base_yaw_deg = 0.0;
  std::vector<double> home;           // joint positions, rad, one per names.joints
  // robot.gains: the joint PD gains, one per names.joints, or both empty for the built-in ones
  // (sim::PdGains::forArm, tuned on the bundled UR5e).
  std::vector<double> kp, kd;          // N m/rad, N m s/rad
  RobotNames names;
  // package://NAME/ of a URDF model: NAME -> folder (absolute; given relative to the scenario).
  std::map<std::string, std::string> packages;
  SourceLoc loc;
  // The YAML place of a name's key (see RobotNames::locs), or of the robot section.
  const SourceLoc& locOf(const std::string& key) const {
    const auto it = names.locs.find(key);
    return it != names.locs.end() ? it->second : loc;
  }
};

struct GripperSpec {
  double grip_force = 40.0;   // closing force per finger, N (model limit about 100 N)
  double open_force = 20.0;   // opening force, N
  SourceLoc loc;
};

struct TableSpec {
  std::array<double, 2> size{0.8, 1.2};        // x and y extent, m
  std::array<double, 2> center_xy{0.45, 0.0};  // world, m
  double height = 0.0;                          // z of the table top, m
  SourceLoc loc;
};

enum class TaskType {
  kPick,       // grasp the target, lift it and hold it
  kPickPlace,  // grasp the target, lift it, put it down in task.place, release and retreat
  kCustom,     // the stage tree in task.stages
};
const char* taskTypeName(TaskType type);  // "pick", "pick_place", "custom"

// Where a pick_place task puts the target down.
struct PlaceSpec {
  std::array<double, 2> region_x{};  // world x interval [lo, hi] for the target's base centre, m
  std::array<double, 2> region_y{};  // world y interval [lo, hi], m
  Distribution yaw_deg = Distribution::fixed(0.0);  // target yaw about world z once placed
  double tolerance = 0.02;     // allowed error of the placed target's base centre, m
  double max_tilt_deg = 10.0;  // allowed tilt of the placed target's axis from world z
  SourceLoc loc;
};

// One value of a custom stage as written in the YAML: a number (integers too), a string, or a
// list of numbers or strings. Absent properties are absent: their defaults are in the schema
// below and are given by the caller of the accessors.
struct StageProperty {
  std::variant<double, std::string, std::vector<double>, std::vector<std::string>> value;
  SourceLoc loc;  // of the value
};

// One node of a custom stage tree (task.stages), validated against the stage catalogue
// (sim/stage_catalogue.cc, which runner/task_builder builds from):
//
//   every stage      name (string, default: the type), max_solutions (integer >= 1),
//                    timeout_s (> 0)
//   serial, alternatives, fallbacks
//                    children (list of stages, at least one)
//   current_state    -
//   fixed_state      exactly one of joints (one number per arm joint, rad) | named (home)
//   gripper          width: open | close (required; force-controlled: close grips with
//                    gripper.grip_force)
//   connect          planner (RRTConnect | RRTstar | PRM | BiTRRT | KPIECE1; default
//                    RRTConnect), time_budget_s (> 0)
//   move_to          exactly one of joints (one number per arm joint, rad) | named (home) |
//                    position (3 numbers, world m: TCP target, orientation kept)
//   move_relative    direction (3 numbers, not all zero; required), frame (world | tcp; default
//                    world), min_distance (> 0; required), max_distance (>= min_distance;
//                    required), m
//   compute_ik       max_ik_solutions (integer >= 1, default 8); children: exactly one,
//                    generate_grasps or generate_place_pose
//   generate_grasps  max_candidates (integer >= 1), min_score (in [0, 1])
//   generate_place_pose  -  (uses task.place, which must be given)
//   modify_planning_scene  exactly one of attach (target) | detach (target) |
//                    allow (2 entities) | forbid (2 entities)
//
// Entities are target, table, fingers, gripper and robot: the planner knows the objects only as
// perception found them, so the target is the only object it can name.
//
// The accessors read a property of the expected alternative; an absent property, or one of
// another alternative, reads as absent / the fallback.
struct StageSpec {
  std::string type;   // from the schema above
  std::string name;   // `name:` or, when absent, the type
  std::map<std::string, StageProperty> properties;  // every key except type, name, children
  std::vector<StageSpec> children;
  SourceLoc loc;      // of the stage's map

  bool has(const std::string& key) const { return properties.count(key) > 0; }
  const StageProperty* find(const std::string& key) const;
  std::optional<double> number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  std::optional<std::string> text(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  std::vector<double> vec(const std::string& key) const;            // empty when absent
  std::vector<std::string> texts(const std::string& key) const;     // empty when absent
};

// The `task:` section: what the stage machine is asked to do.
struct TaskSpec {
  TaskType type = TaskType::kPick;
  std::string target;          // name of an object without a count
  double approach_min = 0.10;  // pre-grasp stand-off along the approach direction, m
  double approach_max = 0.15;  //   (a plain number in the YAML means min = max)
  double lift = 0.15;          // lift height after grasping, m
  double hold = 2.0;           // hold time after lifting (pick), s
  double retreat = 0.10;       // move back after releasing (pick_place), m
  int retries = 2;             // re-perceive and re-plan after a failed execution
  double planning_timeout_s = 10.0;  // budget of one Task::plan, s
  std::optional<PlaceSpec> place;    // required for pick_place, optional for custom
  std::vector<StageSpec> stages;     // custom only: children of the root serial container
  SourceLoc loc;
};

struct SuccessSpec {
  double min_lift = 0.10;      // the target must end at least this far above its start, m
  double max_slip = 0.005;     // largest allowed target motion relative to the TCP, m
};

struct BudgetSpec {
  double sim_time_s = 30.0;    // simulated time for the whole episode
  double wall_time_s = 120.0;  // wall-clock time for the whole episode
};

// How the episodes perceive (the optional `perception:` section).
struct PerceptionSpec {
  // Every camera captures at each look and perception runs once on their clouds fused in the
  // world frame (each camera's normals oriented toward it, its robot pixels removed); otherwise
  // only the first camera looks.
  bool fuse_cameras = false;
};

struct Scenario {
  std::string file;            // the path it was loaded from
  std::string name;
  uint64_t seed = 0;           // default seed when the CLI gives none
  RobotSpec robot;
  GripperSpec gripper;
  TableSpec table;
  std::vector<ObjectSpec> objects;
  std::vector<CameraSpec> cameras;
  PerceptionSpec perception;
  TaskSpec task;
  SuccessSpec success;
  BudgetSpec budgets;
  // "file:line:column: warning: ..." for what loads but may not be what the author meant (a
  // mesh that collides as a hull much larger than itself); the CLI prints them.
  std::vector<std::string> warnings;
};

// All validation errors of one file, each "file:line:column: error: message".
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<std::string> errors);
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::vector<std::string> errors_;
};

// Parses and validates; collects every error of the file and throws them together.
Scenario loadScenario(const std::string& path);
Scenario parseScenario(const std::string& yaml_text, const std::string& file_name);

// Why perception could not find the scenario's target in some episode, as "file:line:column:
// error: ..." lines (empty when it can): a target perception cannot see would end every episode
// as a miss, which says nothing about the grasp. Checked before any episode that perceives
// (`run`, `batch` and `perceive` without --oracle); the oracle is told the truth and needs none
// of it:
//  - the target stands at least 25 mm tall (perception drops the 15 mm above the table top);
//  - no other object has its colour (sim/colour.h): the target is told apart by its colour;
//  - the first camera (the one episodes look through) sees every corner of the box the target's
//    centre may be drawn in, from the table top to its highest top.
std::vector<std::string> targetPerceptionErrors(const Scenario& s);

// ---- one concrete draw -------------------------------------------------------------------

struct ObjectInstance {
  std::string name;   // the spec's name, or name_1 .. name_n for the copies of a counted one
  int spec = -1;      // index of its ObjectSpec in scenario.objects
  ShapeKind shape = ShapeKind::kCylinder;
  double radius = 0.0;                                     // cylinder, m
  Eigen::Vector3d size = Eigen::Vector3d::Zero();          // box full extents x, y, z; mesh bounds, m
  double height = 0.0;                                     // z extent, m
  std::shared_ptr<const ObjectMesh> mesh;                  // mesh
  double scale = 1.0;                                      // mesh: file units to m
  double mass = 0.0;
  double friction = 1.0;  // sliding, of its contacts with the pads and the table (sim::Scene)
  // The body frame: a cylinder's and a box's at the geometric centre, a mesh's at the file's
  // origin (scaled), so that its lowest vertex rests on the table.
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  std::array<float, 4> rgba{};
  // Welded to the world (no free joint). A planner's static obstacles are fixed: MuJoCo never
  // tests two bodies welded to the world against each other, so object-table pairs cost nothing.
  bool fixed = false;
};

struct CameraInstance {
  std::string name;
  int width = 640, height = 480;
  double fovy_deg = 58.0;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  // optical frame (z forward, y down)
  double near = 0.05, far = 5.0;
  bool shadows = false;
  CameraNoise noise;
};

struct SceneInstance {
  const Scenario* scenario = nullptr;  // what it was drawn from (outlives the instance)
  uint64_t seed = 0;
  double table_thickness = 0.05;  // m, below the top; a planner makes it solid to the floor
  double table_top_padding = 0.0; // m the top is raised by (a planner's margin above it)
  bool floor = true;              // a planner whose table reaches the floor needs no floor
  std::vector<ObjectInstance> objects;
  std::vector<CameraInstance> cameras;
  int targetIndex() const;  // index of task.target in objects
};

class SampleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Deterministic: the same scenario and seed give the same instance. Objects are placed by
// bounded rejection sampling so that their footprints do not overlap and lie on the table;
// throws SampleError naming the object when that fails.
//
// The engine is std::mt19937_64 seeded with deriveSeed(seed, SeedStream::kSceneSample, 0)
// (sim/seeds.h). Draw order: each object in file order: first, for an object with a count
// [lo, hi], the number of copies n (std::uniform_int_distribution<int>(lo, hi); nothing when
// lo == hi); then for each of its n copies (the one object when it has no count): radius and
// height (cylinder), size x, y, z (box) or scale (mesh), mass (or a mesh's density), friction,
// then y, x (in this order) per
// placement try, then yaw; then each camera in file order: position x, y, z, then look_at x,
// y, z. A normal is truncated to its validated support (mean +- 3 sigma) by redrawing; fixed
// values draw nothing.
SceneInstance sample(const Scenario& scenario, uint64_t seed);

// Orientation of a camera's optical frame (x right, y down, z forward) at `eye` looking at
// `target` (which must differ from eye), with world up (+z) as image up; looking straight
// down or up, world +x is image up.
Eigen::Matrix3d lookAtRotation(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);

}  // namespace graspsim::sim
