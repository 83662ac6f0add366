// The stage catalogue (scenario/stage_catalogue.h) and the task builder agree: the builder builds
// exactly the catalogue's types, and every value the catalogue's rules allow, written in a
// scenario file, both validates and builds, in a real planning scene of the bundled scenario.
#include "runner/task_builder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "planner/planning_scene.h"
#include "planner/robot_model.h"
#include "scenario/stage_catalogue.h"
#include "sim/scene.h"
#include "support/files.h"

namespace graspsim::runner {
namespace {

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// One value of each kind that the property's rule allows: every choice, every entity (each in a
// pair with the next), one number.
std::vector<std::string> allowedValues(const scenario::PropRule& prop) {
  switch (prop.kind) {
    case scenario::PropKind::kNumber:
    case scenario::PropKind::kInteger:
      for (double v : {0.1, 1.0, 2.0, 8.0}) {
        if (prop.range.contains(v) && (prop.kind == scenario::PropKind::kNumber || v == std::floor(v))) return {fmt(v)};
      }
      ADD_FAILURE() << prop.key << ": no example value in " << prop.range.str();
      return {};
    case scenario::PropKind::kChoice:
      return {prop.choices.begin(), prop.choices.end()};
    case scenario::PropKind::kNumbers:
      if (prop.per_arm_joint) return {"[0, -1.5708, 1.5708, -1.5708, -1.5708, 0]"};  // the bundled arm's 6
      if (prop.count == 3) return {"[0.4, 0.0, 0.3]"};
      ADD_FAILURE() << prop.key << ": no example list of " << prop.count;
      return {};
    case scenario::PropKind::kEntities: {
      const std::vector<std::string_view>& e = scenario::planningEntities();
      std::vector<std::string> out;
      for (std::size_t i = 0; i < e.size(); ++i) {
        std::string pair(1, '[');  // appended: GCC 12 warns falsely (-Wrestrict) on "[" + ...
        pair.append(e[i]).append(", ").append(e[(i + 1) % e.size()]).push_back(']');
        out.push_back(pair);
      }
      return out;
    }
  }
  return {};
}

// Flow-style YAML maps of stages of `rule`: one with every property at its first allowed value
// (of an exactly-one group, the first key), then one per other value and per other key.
std::vector<std::string> stageVariants(const scenario::StageRule& rule) {
  const auto in = [](const std::vector<std::string_view>& v, std::string_view k) {
    return std::find(v.begin(), v.end(), k) != v.end();
  };
  std::vector<std::string> children = {""};
  if (rule.max_children > 0) {
    children.clear();
    if (rule.child_types.empty()) {
      children.push_back(", children: [{type: current_state}]");
    } else {
      for (scenario::StageType type : rule.child_types) {
        for (const std::string& child : stageVariants(scenario::stageRule(type))) {
          children.push_back(std::string(", children: [").append(child).append("]"));
        }
      }
    }
  }
  // (key, value) of the base and the alternatives.
  std::vector<std::pair<std::string_view, std::string>> base;
  std::vector<std::vector<std::pair<std::string_view, std::string>>> variants;
  for (const scenario::PropRule& prop : rule.props) {
    const std::vector<std::string> values = allowedValues(prop);
    if (values.empty()) continue;
    const bool grouped = in(rule.exactly_one, prop.key);
    if (!grouped || prop.key == rule.exactly_one.front()) base.emplace_back(prop.key, values.front());
    for (std::size_t i = grouped && prop.key != rule.exactly_one.front() ? 0 : 1; i < values.size(); ++i) {
      variants.push_back({{prop.key, values[i]}});
    }
  }
  const auto write = [&](const std::vector<std::pair<std::string_view, std::string>>& changes,
                         const std::string& kids) {
    std::string yaml = "{type: ";
    yaml.append(scenario::stageTypeName(rule.type));
    std::vector<std::pair<std::string_view, std::string>> props = base;
    for (const auto& [key, value] : changes) {
      // An exactly-one key replaces the group's base key; any other replaces its own value.
      props.erase(std::remove_if(props.begin(), props.end(),
                                 [&](const auto& p) {
                                   return p.first == key ||
                                          (in(rule.exactly_one, key) && in(rule.exactly_one, p.first));
                                 }),
                  props.end());
      props.emplace_back(key, value);
    }
    for (const auto& [key, value] : props) yaml.append(", ").append(key).append(": ").append(value);
    return yaml.append(kids).append("}");
  };
  std::vector<std::string> out;
  for (const std::string& kids : children) out.push_back(write({}, kids));
  for (const auto& v : variants) out.push_back(write(v, children.front()));
  return out;
}

class StageCatalogueTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string text = graspsim::testing::readText("scenarios/pick_place_cylinder.yaml");
    ASSERT_NE(text.find("  type: pick_place"), std::string::npos);
    head_ = text;
    head_.replace(head_.find("  type: pick_place"), std::string("  type: pick_place").size(), "  type: custom");
    head_.insert(head_.find("\nsuccess:"), "\n  stages:\n");
    // The planning scene of the bundled scenario with its true objects.
    const scenario::Scenario& sc = scenario();
    instance_ = scenario::sample(sc, 1);
    scene_ = sim::Scene::compile(instance_);
    world_ = std::make_unique<sim::World>(scene_);
    robot_ = std::make_unique<planner::RobotModel>(planner::RobotModel::fromMujoco(*scene_));
    planning_ = std::make_unique<planner::PlanningScene>(sc, instance_.objects);
    ctx_ = std::make_unique<planner::stages::StageContext>(*robot_, instance_.targetIndex(), 1);
    in_.context = ctx_.get();
    in_.current = planner::stages::makeState(world_->armQ(), *planning_);
    planner::stages::GraspOption g;
    g.X_WT.translation() = instance_.objects[0].X_WO.translation();
    g.width = 2 * instance_.objects[0].radius;
    in_.grasps = {g};
    in_.place_poses = {instance_.objects[0].X_WO};
  }

  const scenario::Scenario& scenario() {
    if (!scenario_) scenario_ = scenario::loadScenario("scenarios/pick_place_cylinder.yaml");
    return *scenario_;
  }

  // The bundled pick_place scenario made custom, with `stage` after a current_state.
  // The tree [current_state, STAGE]; after an attach, a lift too: a tree that attaches the
  // target and never raises it cannot reach success.min_lift, which the parser refuses.
  std::string withStage(const std::string& stage) const {
    std::string stages = std::string("    - {type: current_state}\n    - ").append(stage).append("\n");
    if (stage.find("attach: target") != std::string::npos) stages.append(kLift);
    std::string text = head_;
    text.insert(text.find("  stages:\n") + 10, stages);
    return text;
  }
  static constexpr const char* kLift =
      "    - {type: move_relative, direction: [0, 0, 1], min_distance: 0.1, max_distance: 0.15}\n";
  static std::size_t stagesOf(const std::string& stage) {
    return stage.find("attach: target") != std::string::npos ? 3 : 2;
  }

  std::string head_;
  std::optional<scenario::Scenario> scenario_;
  scenario::SceneInstance instance_;
  std::shared_ptr<const sim::Scene> scene_;
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<planner::RobotModel> robot_;
  std::unique_ptr<planner::PlanningScene> planning_;
  std::unique_ptr<planner::stages::StageContext> ctx_;
  TaskInputs in_;
};

TEST_F(StageCatalogueTest, TheBuilderBuildsExactlyTheCatalogueTypes) {
  std::set<scenario::StageType> types, catalogue, builder;
  for (const auto& [type, name] : scenario::kStageTypeNames) types.insert(type);
  for (const scenario::StageRule& r : scenario::stageCatalogue()) catalogue.insert(r.type);
  for (scenario::StageType t : buildableStageTypes()) builder.insert(t);
  EXPECT_EQ(catalogue, types);
  EXPECT_EQ(builder, types);
}

TEST_F(StageCatalogueTest, EveryValueTheCatalogueAllowsValidatesAndBuilds) {
  int built = 0;
  for (const scenario::StageRule& rule : scenario::stageCatalogue()) {
    bool child_only = false;
    for (const scenario::StageRule& r : scenario::stageCatalogue()) {
      child_only |= std::find(r.child_types.begin(), r.child_types.end(), rule.type) != r.child_types.end();
    }
    if (child_only) continue;  // written inside its parent's variants
    for (const std::string& stage : stageVariants(rule)) {
      SCOPED_TRACE(stage);
      const std::string text = withStage(stage);
      std::optional<scenario::Scenario> sc;
      try {
        sc = scenario::parseScenario(text, std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/catalogue.yaml");
      } catch (const scenario::ScenarioError& e) {
        ADD_FAILURE() << "the catalogue allows it, the parser rejects it:\n" << e.what();
        continue;
      }
      ASSERT_EQ(sc->task.stages.size(), stagesOf(stage));
      try {
        const std::unique_ptr<planner::task::Task> task = buildTask(*sc, in_);
        EXPECT_EQ(task->report().children.size(), stagesOf(stage));
        ++built;
      } catch (const std::exception& e) {
        ADD_FAILURE() << "the catalogue allows it, the builder rejects it: " << e.what();
      }
    }
  }
  EXPECT_GT(built, 25);
}

// A type that lives only inside another (generate_grasps in compute_ik) is refused elsewhere,
// by the parser, so that the builder never meets it.
TEST_F(StageCatalogueTest, ChildOnlyTypesAreRejectedOutsideTheirParent) {
  try {
    scenario::parseScenario(withStage("{type: generate_grasps}"),
                            std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/c.yaml");
    FAIL() << "no ScenarioError";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("a generate_grasps stage stands only inside compute_ik"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace graspsim::runner
