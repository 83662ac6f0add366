#include "scenario/stage_catalogue.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/enum_names.h"
#include "common/yaml_diagnostics.h"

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

// --- the types plugins declare ------------------------------------------------------------------

namespace graspsim::scenario {

namespace {

struct PluginTypes {
  std::mutex mutex;
  std::map<std::string, std::unique_ptr<PluginStageType>, std::less<>> types;
};

PluginTypes& pluginTypes() {
  static PluginTypes types;
  return types;
}

bool validKey(const std::string& key) {
  return !key.empty() && key.size() <= 64 &&
         std::all_of(key.begin(), key.end(), [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; });
}

// Why `rule` cannot be declared; empty when it can.
std::string invalidRule(const graspsim::StagePropertyRule& rule, const std::vector<std::string>& earlier) {
  using Kind = graspsim::StagePropertyRule::Kind;
  const std::string what = "property '" + rule.key + "'";
  if (!validKey(rule.key)) return what + ": a key is 1 to 64 characters of lower-case letters, digits and '_'";
  std::vector<std::string_view> reserved = {"type", "name", "children"};
  for (const PropRule& p : commonStageProps()) reserved.push_back(p.key);
  if (std::find(reserved.begin(), reserved.end(), rule.key) != reserved.end()) {
    return what + ": every stage has it already (" + common::yaml::join(reserved, ", ") + ")";
  }
  if (std::find(earlier.begin(), earlier.end(), rule.key) != earlier.end()) return what + " is declared twice";
  if (std::isnan(rule.min) || std::isnan(rule.max) || rule.min > rule.max) {
    return what + ": its bounds [" + std::to_string(rule.min) + ", " + std::to_string(rule.max) + "] are empty";
  }
  if (rule.kind == Kind::kChoice) {
    if (rule.choices.empty()) return what + ": a choice needs choices";
    for (std::size_t i = 0; i < rule.choices.size(); ++i) {
      if (rule.choices[i].empty()) return what + ": choice " + std::to_string(i + 1) + " is empty";
      if (std::find(rule.choices.begin(), rule.choices.begin() + static_cast<std::ptrdiff_t>(i), rule.choices[i]) !=
          rule.choices.begin() + static_cast<std::ptrdiff_t>(i)) {
        return what + ": the choice '" + rule.choices[i] + "' is given twice";
      }
    }
  }
  return "";
}

PropKind propKind(graspsim::StagePropertyRule::Kind kind) {
  using Kind = graspsim::StagePropertyRule::Kind;
  switch (kind) {
    case Kind::kNumber: return PropKind::kNumber;
    case Kind::kInteger: return PropKind::kInteger;
    case Kind::kChoice: return PropKind::kChoice;
    case Kind::kNumbers: return PropKind::kNumbers;
  }
  throw std::invalid_argument("a stage property of an unknown kind");
}

}  // namespace

void addPluginStageType(const std::string& name, const std::string& origin, const graspsim::StageDeclaration& declaration) {
  if (common::valueOf(kStageTypeNames, name)) throw std::invalid_argument("'" + name + "' is a built-in stage type");
  auto type = std::make_unique<PluginStageType>();
  type->name = name;
  type->origin = origin;
  type->role = declaration.role;
  std::vector<std::string> keys;
  for (const graspsim::StagePropertyRule& rule : declaration.properties) {
    if (std::string why = invalidRule(rule, keys); !why.empty()) {
      throw std::invalid_argument("stage type '" + name + "': " + why);
    }
    keys.push_back(rule.key);
    PropRule prop{.key = type->text.emplace_back(rule.key),
                  .kind = propKind(rule.kind),
                  .range = {rule.min, rule.max, false, false},
                  .count = rule.count,
                  .required = rule.required,
                  .per_arm_joint = rule.kind == graspsim::StagePropertyRule::Kind::kNumbers && rule.count == 0};
    for (const std::string& c : rule.choices) prop.choices.push_back(type->text.emplace_back(c));
    type->props.push_back(std::move(prop));
  }
  PluginTypes& all = pluginTypes();
  const std::lock_guard lock(all.mutex);
  if (const auto it = all.types.find(name); it != all.types.end()) {
    throw std::invalid_argument("the stage type '" + name + "' is declared twice: by " + it->second->origin + " and by " +
                                origin);
  }
  all.types.emplace(name, std::move(type));
}

void removePluginStageType(const std::string& name) {
  PluginTypes& all = pluginTypes();
  const std::lock_guard lock(all.mutex);
  all.types.erase(name);
}

const PluginStageType* pluginStageType(std::string_view name) {
  PluginTypes& all = pluginTypes();
  const std::lock_guard lock(all.mutex);
  const auto it = all.types.find(name);
  return it == all.types.end() ? nullptr : it->second.get();
}

std::vector<std::string> pluginStageTypeNames() {
  PluginTypes& all = pluginTypes();
  const std::lock_guard lock(all.mutex);
  std::vector<std::string> names;
  for (const auto& entry : all.types) names.push_back(entry.first);
  return names;
}

}  // namespace graspsim::scenario
