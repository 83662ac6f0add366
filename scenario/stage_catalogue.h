// The stage catalogue: every stage type a custom task tree (task.stages) may use, with its
// typed properties and their rules, declared once. The scenario parser validates the YAML
// against it (file:line:column); runner/task_builder builds a stage for every type in it, and a
// test walks it so that the two cannot disagree. Documented for users at StageSpec in
// scenario/task.h.
#pragma once

#include <cstddef>
#include <limits>
#include <string_view>
#include <vector>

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

}  // namespace graspsim::scenario
