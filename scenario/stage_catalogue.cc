#include "scenario/stage_catalogue.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace graspsim::scenario {

using namespace common;  // the value ranges

namespace {

constexpr Range kAtLeastOne{1.0, kInf, false, false};

}  // namespace

const std::vector<std::string_view>& planningEntities() {
  static const std::vector<std::string_view> entities = {"target", "table", "fingers", "gripper", "robot"};
  return entities;
}

const std::vector<PropRule>& commonStageProps() {
  static const std::vector<PropRule> props = {
      {.key = "max_solutions", .kind = PropKind::kInteger, .range = kAtLeastOne},
      {.key = "timeout_s", .kind = PropKind::kNumber, .range = kPositive},
  };
  return props;
}

const std::vector<StageRule>& stageCatalogue() {
  const PropRule joints{.key = "joints", .kind = PropKind::kNumbers, .per_arm_joint = true};
  const PropRule named{.key = "named", .kind = PropKind::kChoice, .choices = {"home"}};
  static const std::vector<StageRule> schema = {
      {.type = StageType::kSerial, .min_children = 1, .max_children = kUnbounded},
      {.type = StageType::kAlternatives, .min_children = 1, .max_children = kUnbounded},
      {.type = StageType::kFallbacks, .min_children = 1, .max_children = kUnbounded},
      {.type = StageType::kCurrentState},
      {.type = StageType::kFixedState, .props = {joints, named}, .exactly_one = {"joints", "named"}},
      {.type = StageType::kGripper,
       .props = {{.key = "width",
                  .kind = PropKind::kChoice,
                  .choices = {"open", "close"},
                  .required = true,
                  .note = "the gripper is force-controlled: close grips with gripper.grip_force"}}},
      {.type = StageType::kConnect,
       .props = {{.key = "planner",
                  .kind = PropKind::kChoice,
                  .choices = {"RRTConnect", "RRTstar", "PRM", "BiTRRT", "KPIECE1"}},
                 {.key = "time_budget_s", .kind = PropKind::kNumber, .range = kPositive}}},
      {.type = StageType::kMoveTo,
       .props = {joints, named, {.key = "position", .kind = PropKind::kNumbers, .count = 3}},
       .exactly_one = {"joints", "named", "position"}},
      {.type = StageType::kMoveRelative,
       .props = {{.key = "direction", .kind = PropKind::kNumbers, .count = 3, .required = true, .nonzero = true},
                 {.key = "frame", .kind = PropKind::kChoice, .choices = {"world", "tcp"}},
                 {.key = "min_distance", .kind = PropKind::kNumber, .range = kPositive, .required = true},
                 {.key = "max_distance",
                  .kind = PropKind::kNumber,
                  .range = kPositive,
                  .required = true,
                  .at_least = "min_distance"}}},
      {.type = StageType::kComputeIk,
       .props = {{.key = "max_ik_solutions", .kind = PropKind::kInteger, .range = kAtLeastOne}},
       .min_children = 1,
       .max_children = 1,
       .child_types = {StageType::kGenerateGrasps, StageType::kGeneratePlacePose}},
      {.type = StageType::kGenerateGrasps,
       .props = {{.key = "max_candidates", .kind = PropKind::kInteger, .range = kAtLeastOne},
                 {.key = "min_score", .kind = PropKind::kNumber, .range = kUnit}}},
      {.type = StageType::kGeneratePlacePose, .needs_place = true},
      {.type = StageType::kModifyPlanningScene,
       .props = {{.key = "attach", .kind = PropKind::kChoice, .choices = {"target"}, .note = kTargetOnly},
                 {.key = "detach", .kind = PropKind::kChoice, .choices = {"target"}, .note = kTargetOnly},
                 {.key = "allow", .kind = PropKind::kEntities, .count = 2},
                 {.key = "forbid", .kind = PropKind::kEntities, .count = 2}},
       .exactly_one = {"attach", "detach", "allow", "forbid"}},
  };
  return schema;
}

const StageRule& stageRule(StageType type) {
  for (const StageRule& r : stageCatalogue()) {
    if (r.type == type) return r;
  }
  throw std::logic_error(std::string("the stage catalogue lacks the type ") + stageTypeName(type));
}

}  // namespace graspsim::scenario
