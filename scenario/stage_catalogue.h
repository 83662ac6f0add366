// The stage catalogue: every stage type a custom task tree (task.stages) may use, with its
// typed properties and their rules, declared once. The scenario parser validates the YAML
// against it (file:line:column); runner/task_builder builds a stage for every type in it, and a
// test walks it so that the two cannot disagree. Documented for users at StageSpec in
// scenario/task.h. Plugins add leaf types of their own (<graspsim/stage.h>) through the
// registry, which declares them here.
#pragma once

#include <cstddef>
#include <deque>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <graspsim/stage.h>

#include "common/value_range.h"
#include "scenario/task.h"

namespace graspsim::scenario {

enum class PropKind {
  kNumber,    // a plain number in `range`
  kInteger,   // an integer in `range`
  kChoice,    // one of `choices`
  kNumbers,   // a list of exactly `count` numbers (one per arm joint if per_arm_joint)
  kEntities,  // a list of exactly `count` different planning-scene entities
};

struct PropRule {
  std::string_view key;
  PropKind kind = PropKind::kNumber;
  common::Range range = common::kAnyValue;
  std::vector<std::string_view> choices = {};
  size_t count = 0;
  bool required = false;
  bool nonzero = false;         // kNumbers: not all zero
  bool per_arm_joint = false;   // kNumbers: as many as the arm has joints (robot.names.joints)
  std::string_view at_least{};  // kNumber: not less than this other property of the stage
  std::string_view note{};      // why the choices are what they are, in the error message
};

struct StageRule {
  StageType type;
  std::vector<PropRule> props = {};
  std::vector<std::string_view> exactly_one = {};  // exactly one of these keys must be given
  size_t min_children = 0;
  size_t max_children = 0;                         // 0: no `children` key at all
  std::vector<StageType> child_types = {};         // empty: any
  bool needs_place = false;                        // task.place must be given
};

// Why a modify_planning_scene stage may attach and detach only the target.
inline constexpr std::string_view kTargetOnly = "the planner knows the objects only as perception found them";

inline constexpr std::size_t kUnbounded = std::numeric_limits<std::size_t>::max();

// What allow and forbid may name: the planner knows the objects only as perception found them,
// so the target is the only object it can name.
const std::vector<std::string_view>& planningEntities();
// Properties every stage may have, besides `type` and `name`.
const std::vector<PropRule>& commonStageProps();
// The stage types, in documentation order.
const std::vector<StageRule>& stageCatalogue();
const StageRule& stageRule(StageType type);

// A stage type a plugin declared: a leaf of the tree (no children) with its own properties.
struct PluginStageType {
  std::string name;
  std::string origin;  // the plugin's file
  graspsim::StageRole role = graspsim::StageRole::kPropagating;
  std::vector<PropRule> props;  // views into `text`
  std::deque<std::string> text;  // a deque: its strings stay where they are as it grows
};

// Declares a plugin's stage type, for the parser. Throws std::invalid_argument naming what is
// wrong: the name of a built-in type or of another plugin's, a bad or repeated property key
// (or one every stage has), a choice without choices, min > max, a NaN bound. Not meant to race
// with parsing: plugins are loaded before any scenario is read.
void addPluginStageType(const std::string& name, const std::string& origin, const graspsim::StageDeclaration& declaration);
// Forgets a type (a plugin whose registration failed part way).
void removePluginStageType(const std::string& name);
// nullptr when no plugin declared `name`.
const PluginStageType* pluginStageType(std::string_view name);
std::vector<std::string> pluginStageTypeNames();  // sorted

}  // namespace graspsim::scenario
