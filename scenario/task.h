// The task, success and budgets sections: what the stage machine is asked to do (pick, pick and
// place, or a custom stage tree), what counts as success, and the episode's time budgets.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "common/enum_names.h"
#include "common/source_loc.h"

namespace graspsim::scenario {

using common::Distribution;
using common::SourceLoc;

enum class TaskType {
  kPick,       // grasp the target, lift it and hold it
  kPickPlace,  // grasp the target, lift it, put it down in task.place, release and retreat
  kCustom,     // the stage tree in task.stages
};
inline constexpr common::EnumNames<TaskType, 3> kTaskTypeNames{
    {{TaskType::kPick, "pick"}, {TaskType::kPickPlace, "pick_place"}, {TaskType::kCustom, "custom"}}};
static_assert(common::coversInOrder(kTaskTypeNames));
inline const char* taskTypeName(TaskType type) { return common::nameOf(kTaskTypeNames, type); }

// The stage types of a custom task tree, as task.stages spells them (the schema below; each
// type's rules are scenario/stage_catalogue.h's).
enum class StageType {
  kSerial,
  kAlternatives,
  kFallbacks,
  kCurrentState,
  kFixedState,
  kGripper,
  kConnect,
  kMoveTo,
  kMoveRelative,
  kComputeIk,
  kGenerateGrasps,
  kGeneratePlacePose,
  kModifyPlanningScene,
};
inline constexpr common::EnumNames<StageType, 13> kStageTypeNames{{
    {StageType::kSerial, "serial"},
    {StageType::kAlternatives, "alternatives"},
    {StageType::kFallbacks, "fallbacks"},
    {StageType::kCurrentState, "current_state"},
    {StageType::kFixedState, "fixed_state"},
    {StageType::kGripper, "gripper"},
    {StageType::kConnect, "connect"},
    {StageType::kMoveTo, "move_to"},
    {StageType::kMoveRelative, "move_relative"},
    {StageType::kComputeIk, "compute_ik"},
    {StageType::kGenerateGrasps, "generate_grasps"},
    {StageType::kGeneratePlacePose, "generate_place_pose"},
    {StageType::kModifyPlanningScene, "modify_planning_scene"},
}};
static_assert(common::coversInOrder(kStageTypeNames));
inline const char* stageTypeName(StageType type) { return common::nameOf(kStageTypeNames, type); }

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
// (scenario/stage_catalogue.cc, which runner/task_builder builds from):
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
// A plugin loaded with --plugin adds leaf types with the properties it declares
// (<graspsim/stage.h>).
//
// The accessors read a property of the expected alternative; an absent property, or one of
// another alternative, reads as absent / the fallback.
struct StageSpec {
  // From the schema above; empty for a plugin's type, and while an unknown type is reported.
  std::optional<StageType> type;
  // A type a loaded plugin declared (scenario/stage_catalogue.h: pluginStageType), a leaf
  // whose properties are those the plugin declared.
  std::string plugin_type;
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
  // The type as task.stages spells it.
  std::string typeName() const { return type ? stageTypeName(*type) : plugin_type; }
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
  // The target must end at least this far above its start, m; not more than the task can lift
  // it (checkLiftReachable: an error at its line).
  double min_lift = 0.10;
  double max_slip = 0.005;     // largest allowed target motion relative to the TCP, m
};

struct BudgetSpec {
  double sim_time_s = 30.0;    // simulated time for the whole episode
  double wall_time_s = 120.0;  // wall-clock time for the whole episode
};

}  // namespace graspsim::scenario
