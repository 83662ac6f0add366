// The task, success and budgets sections; a custom task's stage tree is parseStageTree's
// (scenario/stage_parser.h).
#include "scenario/parse_sections.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scenario/stage_parser.h"

namespace graspsim::scenario {

using namespace common::yaml;
using namespace common;  // the value ranges

namespace {

void checkTarget(Parser& p, const YAML::Node& n, const std::string& target,
                 const std::vector<ObjectSpec>& objects) {
  std::vector<std::string> names;
  for (const ObjectSpec& o : objects) {
    if (o.name == target) {
      if (o.count) {
        p.error(n.Mark(), "'task.target' names object '" + target +
                              "', which has a count; the target must be a single object");
      }
      return;
    }
    if (!o.name.empty()) names.push_back(o.name);
  }
  // Without any parsed object name the objects' own errors already say what is wrong.
  if (names.empty()) return;
  constexpr std::size_t kListed = 20;  // a clutter of hundreds is named by its first ones
  const auto listed_end = names.begin() + static_cast<std::ptrdiff_t>(std::min(names.size(), kListed));
  std::string listed = join(std::vector<std::string>(names.begin(), listed_end), ", ");
  if (names.size() > kListed) listed += ", ... (" + std::to_string(names.size() - kListed) + " more)";
  p.error(n.Mark(), "'task.target' names no object: '" + target + "'; objects are: " + listed);
}

std::optional<TaskType> parseTaskType(Parser& p, Fields& f) {
  const std::optional<std::string> type = f.text("type", kRequired);
  if (!type) return std::nullopt;
  if (const std::optional<TaskType> t = valueOf(kTaskTypeNames, *type)) return t;
  p.error(f.get("type")->Mark(), "unknown task type '" + *type + "' in 'task.type'; expected one of: " +
                                     namesOf(kTaskTypeNames));
  return std::nullopt;
}

// approach: a number (min = max) or {min, max}, both > 0 and min <= max.
void parseApproach(Parser& p, Fields& f, TaskSpec& task) {
  const std::optional<YAML::Node> n = f.get("approach");
  if (!n) return;
  const std::string path = f.path("approach");
  if (!n->IsMap()) {
    if (!n->IsScalar()) {
      p.error(n->Mark(), keyName(path) + " must be a number or {min, max}, got " + describe(*n));
    } else if (const auto v = p.number(*n, path, kPositive)) {
      task.approach_min = task.approach_max = *v;
    }
    return;
  }
  Fields a(p, *n, path);
  a.allowOnly({"min", "max"});
  const auto lo = a.number("min", kPositive, kRequired);
  const auto hi = a.number("max", kPositive, kRequired);
  if (!lo || !hi) return;
  if (*lo > *hi) {
    p.error(n->Mark(), keyName(path) + " must have min <= max, got min " + fmtNumber(*lo) +
                           " and max " + fmtNumber(*hi));
    return;
  }
  task.approach_min = *lo;
  task.approach_max = *hi;
}

// One axis of place.region: [lo, hi] with lo < hi.
std::optional<std::array<double, 2>> parseInterval(Parser& p, Fields& f, std::string_view key) {
  const auto v = f.numbers<2>(key, kAnyValue, kRequired);
  if (!v) return std::nullopt;
  if ((*v)[0] >= (*v)[1]) {
    p.error(f.get(key)->Mark(), keyName(f.path(key)) + " must be [lo, hi] with lo < hi, got [" +
                                    fmtNumber((*v)[0]) + ", " + fmtNumber((*v)[1]) + "]");
    return std::nullopt;
  }
  return v;
}

// The region must lie on the table top. One that reaches nearer the table's edge than the
// target's footprint radius lets a place pose put part of the target's base over the edge, where
// it may tip off: a warning, as only the place poses near that edge do.
void checkRegionOnTable(Parser& p, const YAML::Node& n, const TableSpec& t, const PlaceSpec& place,
                        const ObjectSpec* target) {
  const double x0 = t.center_xy[0] - t.size[0] / 2, x1 = t.center_xy[0] + t.size[0] / 2;
  const double y0 = t.center_xy[1] - t.size[1] / 2, y1 = t.center_xy[1] + t.size[1] / 2;
  const double margin = std::min({place.region_x[0] - x0, x1 - place.region_x[1], place.region_y[0] - y0,
                                  y1 - place.region_y[1]});
  if (margin < 0) {
    p.error(n.Mark(), "'task.place.region' is not on the table top: x in [" +
                          fmtNumber(place.region_x[0]) + ", " + fmtNumber(place.region_x[1]) +
                          "], y in [" + fmtNumber(place.region_y[0]) + ", " +
                          fmtNumber(place.region_y[1]) + "], table x in [" + fmtNumber(x0) + ", " +
                          fmtNumber(x1) + "], y in [" + fmtNumber(y0) + ", " + fmtNumber(y1) + "]");
    return;
  }
  const double radius = target != nullptr ? maxFootprintRadius(*target) : 0.0;
  if (margin >= radius) return;
  p.warning(n.Mark(), "'task.place.region' comes within " + fmtNumber(margin) +
                          " m of the table's edge, less than the footprint radius of '" + target->name + "' (" +
                          fmtNumber(radius) + " m): a place pose there puts part of its base over the edge, and "
                          "it may tip off the table (place_failed)");
}

constexpr Range kTiltDeg{0.0, 90.0, true, false};

std::optional<PlaceSpec> parsePlace(Parser& p, const YAML::Node& n, const TableSpec* table,
                                    const ObjectSpec* target) {
  Fields f(p, n, "task.place");
  if (!f.isMap()) return std::nullopt;
  f.allowOnly({"region", "yaw_deg", "tolerance", "max_tilt_deg"});
  PlaceSpec place;
  place.loc = p.loc(n.Mark());
  if (const auto region = f.get("region", kRequired)) {
    Fields r(p, *region, "task.place.region");
    if (r.isMap()) {
      r.allowOnly({"x", "y"});
      const auto x = parseInterval(p, r, "x");
      const auto y = parseInterval(p, r, "y");
      assign(place.region_x, x);
      assign(place.region_y, y);
      if (x && y && table) checkRegionOnTable(p, *region, *table, place, target);
    }
  }
  assign(place.yaw_deg, f.distribution("yaw_deg", kAngleDeg));
  assign(place.tolerance, f.number("tolerance", kPositive));
  assign(place.max_tilt_deg, f.number("max_tilt_deg", kTiltDeg));
  return place;
}

Misplaced misplacedTaskKeys(std::optional<TaskType> type) {
  Misplaced out;
  if (type && *type != TaskType::kCustom) {
    std::string why = "is only valid for type custom (this task is ";
    why.append(taskTypeName(*type));
    why.push_back(')');
    out.emplace_back("stages", why);
  }
  if (type == TaskType::kPick) {
    out.emplace_back("place", "is not valid for type pick (use type pick_place to place)");
  }
  return out;
}

constexpr Range kRetries{0.0, 1000.0, false, false};

}  // namespace

void parseTask(Parser& p, const YAML::Node& n, const std::vector<ObjectSpec>& objects,
               const TableSpec* table, size_t arm_dof, TaskSpec& task) {
  Fields f(p, n, "task");
  if (!f.isMap()) return;
  task.loc = p.loc(n.Mark());
  const std::optional<TaskType> type = parseTaskType(p, f);
  std::vector<std::string_view> keys = {"type", "target", "approach", "lift", "hold", "retreat",
                                        "retries", "planning_timeout_s"};
  if (!type || *type != TaskType::kPick) keys.push_back("place");
  if (!type || *type == TaskType::kCustom) keys.push_back("stages");
  f.allowOnly(keys, misplacedTaskKeys(type));
  if (type) task.type = *type;
  if (const auto target = f.text("target", kRequired)) {
    task.target = *target;
    checkTarget(p, *f.get("target"), *target, objects);
  }
  parseApproach(p, f, task);
  assign(task.lift, f.number("lift", kPositive));
  assign(task.hold, f.number("hold", kNonNegative));
  assign(task.retreat, f.number("retreat", kPositive));
  if (const auto retries = f.integer("retries", kRetries)) task.retries = static_cast<int>(*retries);
  assign(task.planning_timeout_s, f.number("planning_timeout_s", kPositive));
  const bool place_allowed = !type || *type != TaskType::kPick;
  const std::optional<YAML::Node> place =
      f.get("place", type == TaskType::kPickPlace ? Need::kRequired : Need::kOptional);
  const auto target = std::find_if(objects.begin(), objects.end(),
                                   [&](const ObjectSpec& o) { return o.name == task.target; });
  if (place && place_allowed)
    task.place = parsePlace(p, *place, table, target != objects.end() ? &*target : nullptr);
  const bool custom = !type || *type == TaskType::kCustom;
  const std::optional<YAML::Node> stages =
      f.get("stages", type == TaskType::kCustom ? Need::kRequired : Need::kOptional);
  if (stages && custom) {
    parseStageTree(p, *stages, "task.stages", place.has_value(), arm_dof, task.stages);
  }
}

void parseSuccess(Parser& p, const YAML::Node& n, SuccessSpec& success) {
  Fields f(p, n, "success");
  if (!f.isMap()) return;
  f.allowOnly({"min_lift", "max_slip"});
  assign(success.min_lift, f.number("min_lift", kPositive));
  assign(success.max_slip, f.number("max_slip", kPositive));
}

namespace {

// What a custom tree's stages after the first attach of the target can raise it at most: the
// upward reach of its world-frame move_relative stages, summed over every branch (an upper
// bound). nullopt when nothing attaches, or when a stage after the attach could move the arm
// anywhere (connect, move_to, a tcp-frame move_relative, a generator, a plugin's stage).
struct LiftBound {
  bool attached = false, unbounded = false;
  double up = 0.0;
  std::string stages;  // "'task.stages[3].children[7]'", ...

  void visit(const std::vector<StageSpec>& specs, const std::string& path) {
    for (std::size_t i = 0; i < specs.size(); ++i) {
      const StageSpec& s = specs[i];
      const std::string here = path + "[" + std::to_string(i) + "]";
      if (!s.children.empty() && s.type != StageType::kComputeIk) {
        visit(s.children, here + ".children");
      } else if (!attached) {
        attached = s.type == StageType::kModifyPlanningScene && s.has("attach");
      } else if (s.type == StageType::kMoveRelative && s.text("frame", "world") == "world") {
        const std::vector<double> d = s.vec("direction");
        const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        const double rise = s.number("max_distance", 0.0) * std::max(0.0, d[2] / norm);
        if (rise > 0) stages += (stages.empty() ? "'" : ", '") + here + "'";
        up += rise;
      } else if (s.type == StageType::kMoveRelative || s.type == StageType::kConnect || s.type == StageType::kMoveTo ||
                 s.type == StageType::kComputeIk || s.type == StageType::kFixedState ||
                 s.type == StageType::kCurrentState || !s.type) {
        unbounded = true;
      }
    }
  }
};

}  // namespace

void checkLiftReachable(Parser& p, const YAML::Node* task, const YAML::Node* success, const TaskSpec& spec,
                        const SuccessSpec& criteria) {
  const std::optional<YAML::Node> min_lift =
      success != nullptr && (*success)["min_lift"] ? std::optional((*success)["min_lift"]) : std::nullopt;
  const std::string wanted = "'success.min_lift' (" + fmtNumber(criteria.min_lift) + " m" +
                             (min_lift ? std::string(")") : std::string(", the default)"));
  // Within this margin below the planned lift the arm's tracking under the target's weight
  // (millimetres) decides: a warning.
  constexpr double kTrackingMargin = 0.005;  // m
  const std::string sags = " is within " + fmtNumber(kTrackingMargin * 1000) + " mm of ";
  const std::string may_end = ": the arm sags under the target's weight, so episodes that lift it fully may still "
                              "end not_lifted";
  if (spec.type != TaskType::kCustom) {
    if (criteria.min_lift <= spec.lift - kTrackingMargin) return;
    const std::optional<YAML::Node> lift =
        task != nullptr && (*task)["lift"] ? std::optional((*task)["lift"]) : std::nullopt;
    const std::string given = "'task.lift' (" + fmtNumber(spec.lift) + " m" + (lift ? ")" : ", the default)");
    const YAML::Mark at = min_lift ? min_lift->Mark() : lift ? lift->Mark() : task->Mark();
    if (criteria.min_lift <= spec.lift) {
      p.warning(at, wanted + sags + given + may_end);
      return;
    }
    p.error(at, wanted + " is more than " + given + ": no episode can lift the target that far; lower the one or "
                                                      "raise the other");
    return;
  }
  LiftBound bound;
  bound.visit(spec.stages, "task.stages");
  if (!bound.attached || bound.unbounded || criteria.min_lift <= bound.up - kTrackingMargin) return;
  const YAML::Mark at = min_lift ? min_lift->Mark() : (*task)["stages"].Mark();
  if (criteria.min_lift <= bound.up + 1e-9) {
    p.warning(at, wanted + sags + "what the custom task's stages can raise the target once it is attached (" +
                      fmtNumber(bound.up) + " m)" + may_end);
    return;
  }
  p.error(at, wanted + " is more than the custom task's stages can raise the target once it is attached: " +
                  fmtNumber(bound.up) + " m" +
                  (bound.stages.empty() ? std::string(" (no stage after the attach moves up)")
                                        : " (" + bound.stages + ", at their max_distance)"));
}

void parseBudgets(Parser& p, const YAML::Node& n, BudgetSpec& budgets) {
  Fields f(p, n, "budgets");
  if (!f.isMap()) return;
  f.allowOnly({"sim_time_s", "wall_time_s"});
  assign(budgets.sim_time_s, f.number("sim_time_s", kPositive));
  assign(budgets.wall_time_s, f.number("wall_time_s", kPositive));
}

}  // namespace graspsim::scenario
