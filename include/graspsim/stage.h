// User stage types for `task.type: custom` stage trees, after MoveIt Task Constructor's
// Generator, PropagatingForward and Connecting. A plugin declares a type's role and typed
// properties; the scenario's stage catalogue validates a stage of that type at file:line like
// the built-in ones, and each episode makes a fresh stage from its validated properties.
//
//   registry.addStage("wiggle",
//                     {.role = graspsim::StageRole::kPropagating,
//                      .properties = {{.key = "angle", .min = 0.0, .max = 1.0, .required = true}}},
//                     [](const graspsim::StageProperties& p) { return std::make_unique<Wiggle>(p.number("angle", 0)); });
//
//   task:
//     type: custom
//     stages:
//       - {type: wiggle, angle: 0.3}
//
// A stage sees the robot as a StageState and asks graspsim's planning robot and planning
// scene through StageTools; what it proposes, graspsim checks (joint count, finite values, the
// joint limits, collisions along every segment) and times before the robot follows it.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace graspsim {

// How a stage type takes part in the task: MTC's three primitive kinds.
enum class StageRole {
  kGenerator,    // spawns states from nothing (start states of what follows)
  kPropagating,  // from the state before it, motions to new states (MTC's PropagatingForward)
  kConnecting,   // a motion between the state before it and the state the next stage starts in
};

// A property a stage type declares. Keys are [a-z0-9_], not type, name, children, max_solutions
// or timeout_s (which every stage has).
struct StagePropertyRule {
  enum class Kind {
    kNumber,   // a number in [min, max]
    kInteger,  // an integer in [min, max]
    kChoice,   // one of `choices`
    kNumbers,  // a list of `count` numbers, each in [min, max]; count 0: one per arm joint
  };
  std::string key;
  Kind kind = Kind::kNumber;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices = {};
  std::size_t count = 0;
  bool required = false;
};

struct StageDeclaration {
  StageRole role = StageRole::kPropagating;
  std::vector<StagePropertyRule> properties = {};
};

// The properties a stage tree gives a stage, as the declaration's rules validated them; only
// those the YAML gives (defaults are the stage's own).
class StageProperties {
 public:
  using Value = std::variant<double, std::string, std::vector<double>>;
  StageProperties() = default;
  explicit StageProperties(std::map<std::string, Value> values) : values_(std::move(values)) {}

  bool has(const std::string& key) const { return values_.count(key) != 0; }
  double number(const std::string& key, double fallback) const {  // kNumber, kInteger
    const auto* v = find<double>(key);
    return v != nullptr ? *v : fallback;
  }
  std::string text(const std::string& key, const std::string& fallback) const {  // kChoice
    const auto* v = find<std::string>(key);
    return v != nullptr ? *v : fallback;
  }
  std::vector<double> numbers(const std::string& key) const {  // kNumbers; empty when absent
    const auto* v = find<std::vector<double>>(key);
    return v != nullptr ? *v : std::vector<double>{};
  }
  const std::map<std::string, Value>& values() const { return values_; }

 private:
  template <class T>
  const T* find(const std::string& key) const {
    const auto it = values_.find(key);
    return it == values_.end() ? nullptr : std::get_if<T>(&it->second);
  }
  std::map<std::string, Value> values_;
};

// The robot at a point of the task.
struct StageState {
  std::vector<double> q;                                  // arm joints, rad, robot.names.joints order
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();  // the TCP pose of q, world frame
  bool holding = false;  // the target is attached to the gripper in the planning scene
};

// What a stage may ask of graspsim's planning robot, in the planning scene of the state the
// call works from (a generator's: the scene when the task starts).
class StageTools {
 public:
  virtual ~StageTools() = default;
  virtual std::size_t dof() const = 0;
  virtual std::vector<double> lowerLimits() const = 0;
  virtual std::vector<double> upperLimits() const = 0;
  virtual std::vector<double> home() const = 0;  // the scenario's robot.home
  virtual Eigen::Isometry3d tcpPose(const std::vector<double>& q) const = 0;
  // Collision-free IK solutions of the TCP pose X_WT, nearest `near` first; empty when none.
  virtual std::vector<std::vector<double>> ik(const Eigen::Isometry3d& X_WT, const std::vector<double>& near) const = 0;
  virtual bool collisionFree(const std::vector<double>& q) const = 0;
  // A collision-free joint path from -> to, both ends included (OMPL's RRTConnect within
  // budget_s, in (0, 60]); empty when none was found.
  virtual std::vector<std::vector<double>> planPath(const std::vector<double>& from, const std::vector<double>& to,
                                                    double budget_s) const = 0;
  // The target as perception found it: its pose in the world.
  virtual Eigen::Isometry3d targetPose() const = 0;
};

// A motion a stage proposes: the joint waypoints after its start (at least one). graspsim
// checks each straight segment, from the start on, for joint limits and collisions, and times
// the path at `speed`, a fraction in (0, 1] of the velocity and acceleration limits. Its cost
// is that time plus the stage's `cost` (>= 0). A failure carries only its comment.
struct StageMotion {
  std::vector<std::vector<double>> waypoints;
  double speed = 0.5;
  double cost = 0.0;
  std::string comment;
  bool failed = false;
  static StageMotion failure(std::string why) {
    StageMotion m;
    m.comment = std::move(why);
    m.failed = true;
    return m;
  }
};

// A state a generator spawns: an arm configuration (checked against the limits and for
// collisions) in the scene when the task starts, its cost (>= 0) and comment.
struct SpawnedState {
  std::vector<double> q;
  double cost = 0.0;
  std::string comment;
  bool failed = false;
  static SpawnedState failure(std::string why) {
    SpawnedState s;
    s.comment = std::move(why);
    s.failed = true;
    return s;
  }
};

// One stage of a task tree. Subclass one of the three below, matching the declared role. A
// throw from any of them ends the episode with the outcome plugin_error (layer planning).
class Stage {
 public:
  virtual ~Stage() = default;
  virtual StageRole role() const = 0;
};

class GeneratorStage : public Stage {
 public:
  StageRole role() const final { return StageRole::kGenerator; }
  // Called once per plan: the states, best first.
  virtual std::vector<SpawnedState> spawn(const StageTools& tools) = 0;
};

class PropagatingStage : public Stage {
 public:
  StageRole role() const final { return StageRole::kPropagating; }
  // The motions from `start`; none is a failure.
  virtual std::vector<StageMotion> propagate(const StageState& start, const StageTools& tools) = 0;
};

class ConnectingStage : public Stage {
 public:
  StageRole role() const final { return StageRole::kConnecting; }
  // A motion from `from` whose last waypoint is to.q. Asked only for states that hold the
  // target the same way (or both hold nothing).
  virtual StageMotion connect(const StageState& from, const StageState& to, const StageTools& tools) = 0;
};

}  // namespace graspsim
