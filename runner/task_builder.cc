#include "runner/task_builder.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string_view>

#include "planner/kinematics.h"
#include "scenario/stage_catalogue.h"

namespace graspsim::runner {

namespace task = planner::task;
namespace st = planner::stages;
using T = scenario::StageType;

namespace {

constexpr double kTransitBudgetS = 1.0;  // OMPL budget of one free-space query
constexpr int kIkSolutionsPerGrasp = 4;
// Complete grasps (approach to lift) the pipelines keep, in the order of the perception scores.
// The goal side of a Connect is enumerated in full, and each of its solutions is carried through
// the rest of the task: without a limit pick_place_cylinder seed 3 planned all 46 grasps through
// its transport (235 of 310 ms).
constexpr std::size_t kGraspSolutions = 10;
// Transports (OMPL queries from a lift to a compatible place) per lift: the cheapest place that
// can be reached. All of them (10 lifts x 3 places) took 405 of 503 ms on pick_place_cylinder
// seed 3.
constexpr std::size_t kTransportsPerLift = 1;

planner::PlannerOptions transitOptions(double budget = kTransitBudgetS, const std::string& planner = "RRTConnect") {
  planner::PlannerOptions o;
  o.planner = planner;
  o.time_budget_s = budget;
  return o;
}

const st::RobotState& now(const TaskInputs& in) { return st::robotState(in.current); }

st::SceneChange attachTarget(const TaskInputs& in) {
  return {st::SceneChange::Kind::kAttach, in.context->target, {}, {}, "attach target"};
}

st::SceneChange targetTable(const TaskInputs& in, bool allow) {
  const planner::PlanningScene& scene = now(in).scene;
  return {allow ? st::SceneChange::Kind::kAllow : st::SceneChange::Kind::kForbid,
          -1,
          {scene.objectBody(in.context->target)},
          {scene.tableBody()},
          allow ? "allow target vs table" : "forbid target vs table"};
}

// pick: open, connect, [approach <- grasp IK, close, attach, lift].
void addPick(task::Task& t, const scenario::TaskSpec& spec, const scenario::SuccessSpec& success,
             const TaskInputs& in) {
  st::StageContext& ctx = *in.context;
  t.emplace<st::FixedState>("current state", in.current);
  t.emplace<st::Gripper>("open gripper", ctx, false);
  t.emplace<st::Connect>("move to pre-grasp", ctx, transitOptions());
  auto& grasp = t.emplace<task::SerialContainer>("grasp");
  grasp.setMaxSolutions(kGraspSolutions);
  grasp.emplace<st::MoveRelativeBackward>(
      "approach", ctx, st::RelativeMotion{Eigen::Vector3d::UnitZ(), true, spec.approach_min, spec.approach_max});
  grasp.emplace<st::GraspIk>("grasp pose IK", ctx, now(in).scene, now(in).q, in.grasps, kIkSolutionsPerGrasp);
  grasp.emplace<st::Gripper>("close gripper", ctx, true);
  grasp.emplace<st::ModifyPlanningScene>("attach target", ctx,
                                         std::vector<st::SceneChange>{attachTarget(in), targetTable(in, true)});
  grasp.emplace<st::MoveRelative>(
      "lift", ctx,
      st::RelativeMotion{Eigen::Vector3d::UnitZ(), false, std::min(success.min_lift, spec.lift), spec.lift});
  grasp.emplace<st::ModifyPlanningScene>("forbid target vs table", ctx,
                                         std::vector<st::SceneChange>{targetTable(in, false)});
}

// pick_place: the pick, then connect, [lower <- place pose IK, release, detach, retreat].
void addPlace(task::Task& t, const scenario::TaskSpec& spec, const TaskInputs& in) {
  st::StageContext& ctx = *in.context;
  t.emplace<st::Connect>("transport", ctx, transitOptions()).setMaxSolutionsPerStart(kTransportsPerLift);
  auto& place = t.emplace<task::SerialContainer>("place");
  place.emplace<st::MoveRelativeBackward>("lower", ctx,
                                          st::RelativeMotion{-Eigen::Vector3d::UnitZ(), false, spec.lift, spec.lift});
  place.emplace<st::PlaceIk>("place pose IK", ctx, now(in).scene, now(in).q, in.grasps, in.place_poses);
  place.emplace<st::Gripper>("release", ctx, false);
  place.emplace<st::ModifyPlanningScene>(
      "detach target", ctx,
      std::vector<st::SceneChange>{{st::SceneChange::Kind::kDetach, ctx.target, {}, {}, "detach target"}});
  place.emplace<st::MoveRelative>(
      "retreat", ctx, st::RelativeMotion{-Eigen::Vector3d::UnitZ(), true, 0.5 * spec.retreat, spec.retreat});
}

// --- custom trees ----------------------------------------------------------------------------

class CustomBuilder {
 public:
  CustomBuilder(const scenario::Scenario& sc, const TaskInputs& in) : sc_(sc), in_(in) {}

  void addChildren(task::Container& parent, const std::vector<scenario::StageSpec>& specs) {
    for (std::size_t i = 0; i < specs.size(); ++i) {
      std::unique_ptr<task::Stage> stage = build(specs[i], backwardAt(specs, i));
      const scenario::StageSpec& s = specs[i];
      if (const auto n = s.number("max_solutions")) stage->setMaxSolutions(static_cast<std::size_t>(*n));
      if (const auto t = s.number("timeout_s")) {
        stage->setTimeout(std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(*t)));
      }
      parent.add(std::move(stage));
    }
  }

 private:
  // Names the key's value when `key` is given, the stage otherwise.
  [[noreturn]] void fail(const scenario::StageSpec& s, const std::string& what, const char* key = nullptr) const {
    const scenario::StageProperty* p = key != nullptr ? s.find(key) : nullptr;
    std::string text = p != nullptr ? p->loc.str() : s.loc.str();
    text += ": error: stage '";
    text += s.name;
    text += "' (";
    text += s.typeName();
    text += "): ";
    text += what;
    throw TaskBuildError(text);
  }

  static bool generatesStart(const scenario::StageSpec& s) {
    if (!s.type) {
      const scenario::PluginStageType* plugin = scenario::pluginStageType(s.plugin_type);
      return plugin != nullptr && plugin->role == StageRole::kGenerator;
    }
    if (s.type == T::kComputeIk || s.type == T::kCurrentState || s.type == T::kFixedState) return true;
    if (s.type == T::kSerial) {  // leading backward stages take their start from what follows
      for (const scenario::StageSpec& c : s.children) {
        if (c.type != T::kMoveRelative) return generatesStart(c);
      }
      return false;
    }
    if (s.type == T::kAlternatives || s.type == T::kFallbacks) {
      return !s.children.empty() && generatesStart(s.children.front());
    }
    return false;
  }

  // A move_relative runs backward when it leads up to a generator-rooted sibling (the approach
  // before a grasp); the task core checks that such a run starts its container or follows a
  // connect.
  static bool backwardAt(const std::vector<scenario::StageSpec>& specs, std::size_t i) {
    if (specs[i].type != T::kMoveRelative) return false;
    for (std::size_t j = i + 1; j < specs.size(); ++j) {
      if (specs[j].type != T::kMoveRelative) return generatesStart(specs[j]);
    }
    return false;
  }

  // The bodies of a catalogue entity (scenario::planningEntities).
  std::vector<int> entity(const std::string& name) const {
    const planner::PlanningScene& scene = now(in_).scene;
    if (name == "target") return {scene.objectBody(in_.context->target)};
    if (name == "table") return {scene.tableBody()};
    if (name == "fingers") return scene.fingerBodies();
    if (name == "gripper") return scene.gripperBodies();
    if (name == "robot") return scene.robotBodies();
    throw std::logic_error("task builder: the catalogue entity '" + name + "' has no bodies");
  }

  sim::ArmVector joints(const scenario::StageSpec& s) const {
    // The parser checked the count: one per arm joint.
    const std::vector<double>& v = s.text("named") ? sc_.robot.home : s.vec("joints");  // named: only `home`
    return Eigen::Map<const sim::ArmVector>(v.data(), static_cast<Eigen::Index>(v.size()));
  }

  using Factory = std::unique_ptr<task::Stage> (CustomBuilder::*)(const scenario::StageSpec&, bool backward);

 public:
  // One factory per type of the stage catalogue (scenario/stage_catalogue.h); a test checks that the
  // two list the same types and that every value the catalogue allows builds.
  static const std::map<T, Factory>& factories() {
    static const std::map<T, Factory> table = {
        {T::kSerial, &CustomBuilder::container},
        {T::kAlternatives, &CustomBuilder::container},
        {T::kFallbacks, &CustomBuilder::container},
        {T::kCurrentState, &CustomBuilder::currentState},
        {T::kFixedState, &CustomBuilder::fixedState},
        {T::kGripper, &CustomBuilder::gripper},
        {T::kConnect, &CustomBuilder::connect},
        {T::kMoveTo, &CustomBuilder::moveTo},
        {T::kMoveRelative, &CustomBuilder::moveRelative},
        {T::kComputeIk, &CustomBuilder::computeIk},
        {T::kModifyPlanningScene, &CustomBuilder::modifyPlanningScene},
    };
    return table;
  }

 private:
  std::unique_ptr<task::Stage> build(const scenario::StageSpec& s, bool backward) {
    if (!s.type) {  // a plugin's type (the parser refused unknown ones)
      if (in_.plugin_fault == nullptr) throw std::logic_error("task builder: a plugin's stage without a fault slot");
      return makePluginStage(s, *in_.context, in_.current, sc_.robot.home, *in_.plugin_fault);
    }
    const auto it = factories().find(*s.type);
    if (it == factories().end()) fail(s, "this stage type cannot stand here");  // generate_* outside compute_ik
    return (this->*(it->second))(s, backward);
  }

  std::unique_ptr<task::Stage> container(const scenario::StageSpec& s, bool) {
    std::unique_ptr<task::Container> c;
    if (s.type == T::kSerial) c = std::make_unique<task::SerialContainer>(s.name);
    if (s.type == T::kAlternatives) c = std::make_unique<task::Alternatives>(s.name);
    if (s.type == T::kFallbacks) c = std::make_unique<task::Fallbacks>(s.name);
    addChildren(*c, s.children);
    return c;
  }

  std::unique_ptr<task::Stage> currentState(const scenario::StageSpec& s, bool) {
    return std::make_unique<st::FixedState>(s.name, in_.current);
  }

  std::unique_ptr<task::Stage> fixedState(const scenario::StageSpec& s, bool) {
    return std::make_unique<st::FixedState>(s.name, st::withQ(now(in_), joints(s)));
  }

  std::unique_ptr<task::Stage> gripper(const scenario::StageSpec& s, bool) {
    return std::make_unique<st::Gripper>(s.name, *in_.context, s.text("width", "open") == "close");
  }

  std::unique_ptr<task::Stage> connect(const scenario::StageSpec& s, bool) {
    return std::make_unique<st::Connect>(
        s.name, *in_.context,
        transitOptions(s.number("time_budget_s", kTransitBudgetS), s.text("planner", "RRTConnect")));
  }

  std::unique_ptr<task::Stage> moveTo(const scenario::StageSpec& s, bool) {
    st::StageContext& ctx = *in_.context;
    st::MoveGoal goal;
    if (s.has("position")) {
      const std::vector<double> p = s.vec("position");
      Eigen::Isometry3d X = planner::tcpPose(ctx.robot, now(in_).q);
      X.translation() << p[0], p[1], p[2];
      goal.X_WT = X;
    } else {
      goal.joints = joints(s);
    }
    return std::make_unique<st::MoveTo>(s.name, ctx, goal, transitOptions());
  }

  std::unique_ptr<task::Stage> moveRelative(const scenario::StageSpec& s, bool backward) {
    const std::vector<double> d = s.vec("direction");
    const st::RelativeMotion m{Eigen::Vector3d(d[0], d[1], d[2]), s.text("frame", "world") == "tcp",
                               s.number("min_distance", 0.0), s.number("max_distance", 0.0)};
    if (backward) return std::make_unique<st::MoveRelativeBackward>(s.name, *in_.context, m);
    return std::make_unique<st::MoveRelative>(s.name, *in_.context, m);
  }

  std::unique_ptr<task::Stage> computeIk(const scenario::StageSpec& s, bool) {
    st::StageContext& ctx = *in_.context;
    const scenario::StageSpec& child = s.children.at(0);
    const int max_ik = static_cast<int>(s.number("max_ik_solutions", 8));
    if (child.type == T::kGeneratePlacePose) {
      return std::make_unique<st::PlaceIk>(s.name, ctx, now(in_).scene, now(in_).q, in_.grasps, in_.place_poses,
                                           max_ik);
    }
    std::vector<st::GraspOption> grasps;
    const double min_score = child.number("min_score", 0.0);
    const auto max_candidates = static_cast<std::size_t>(child.number("max_candidates", 1e9));
    for (const st::GraspOption& g : in_.grasps) {
      if (g.score >= min_score && grasps.size() < max_candidates) grasps.push_back(g);
    }
    return std::make_unique<st::GraspIk>(s.name, ctx, now(in_).scene, now(in_).q, std::move(grasps), max_ik);
  }

  std::unique_ptr<task::Stage> modifyPlanningScene(const scenario::StageSpec& s, bool) {
    st::StageContext& ctx = *in_.context;
    st::SceneChange c;
    if (s.has("attach")) {  // the catalogue allows only the target
      c = attachTarget(in_);
    } else if (s.has("detach")) {
      c = {st::SceneChange::Kind::kDetach, ctx.target, {}, {}, "detach target"};
    } else {
      const bool allow = s.has("allow");
      const std::vector<std::string> pair = s.texts(allow ? "allow" : "forbid");
      c = {allow ? st::SceneChange::Kind::kAllow : st::SceneChange::Kind::kForbid, -1, entity(pair.at(0)),
           entity(pair.at(1)), std::string(allow ? "allow " : "forbid ") + pair.at(0) + " vs " + pair.at(1)};
    }
    return std::make_unique<st::ModifyPlanningScene>(s.name, ctx, std::vector<st::SceneChange>{c});
  }

  const scenario::Scenario& sc_;
  const TaskInputs& in_;
};

}  // namespace

std::vector<scenario::StageType> buildableStageTypes() {
  std::vector<scenario::StageType> types;
  for (const auto& [type, factory] : CustomBuilder::factories()) types.push_back(type);
  // Built inside compute_ik, which reads them: not stages of their own.
  types.push_back(T::kGenerateGrasps);
  types.push_back(T::kGeneratePlacePose);
  return types;
}

std::unique_ptr<task::Task> buildTask(const scenario::Scenario& sc, const TaskInputs& in) {
  const scenario::TaskSpec& spec = sc.task;
  std::unique_ptr<task::Task> t;
  switch (spec.type) {
    case scenario::TaskType::kPick:
      t = std::make_unique<task::Task>("pick");
      addPick(*t, spec, sc.success, in);
      break;
    case scenario::TaskType::kPickPlace:
      t = std::make_unique<task::Task>("pick_place");
      addPick(*t, spec, sc.success, in);
      addPlace(*t, spec, in);
      break;
    case scenario::TaskType::kCustom: {
      t = std::make_unique<task::Task>("custom");
      CustomBuilder(sc, in).addChildren(t->root(), spec.stages);
      break;
    }
  }
  t->setTimeout(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(spec.planning_timeout_s)));
  return t;
}

std::vector<Eigen::Isometry3d> placePoses(const scenario::PlaceSpec& place, double table_height, double object_height,
                                          const Eigen::Matrix3d& R_WO, double yaw, int count, double clearance) {
  constexpr int kGrid = 3;
  std::vector<std::pair<double, Eigen::Isometry3d>> poses;
  const double cx = 0.5 * (place.region_x[0] + place.region_x[1]);
  const double cy = 0.5 * (place.region_y[0] + place.region_y[1]);
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R_WO;
      const double x = place.region_x[0] + (place.region_x[1] - place.region_x[0]) * (i + 0.5) / kGrid;
      const double y = place.region_y[0] + (place.region_y[1] - place.region_y[0]) * (j + 0.5) / kGrid;
      X.translation() << x, y, table_height + 0.5 * object_height + clearance;
      poses.emplace_back(std::hypot(x - cx, y - cy), X);
    }
  }
  std::stable_sort(poses.begin(), poses.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Eigen::Isometry3d> out;
  for (std::size_t i = 0; i < poses.size() && static_cast<int>(i) < count; ++i) out.push_back(poses[i].second);
  return out;
}

}  // namespace graspsim::runner
