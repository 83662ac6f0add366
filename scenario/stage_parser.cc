#include "scenario/stage_parser.h"

#include <algorithm>
#include <string>
#include <utility>

#include "common/yaml_diagnostics.h"
#include "scenario/stage_catalogue.h"

namespace graspsim::scenario {

using namespace common;  // the value ranges

namespace {

using namespace common::yaml;

std::vector<std::string_view> namesOf(const std::vector<StageType>& types) {
  std::vector<std::string_view> names;
  for (StageType t : types) names.push_back(stageTypeName(t));
  return names;
}

std::vector<std::string_view> typesWithChildren() {
  std::vector<std::string_view> names;
  for (const StageRule& r : stageCatalogue()) {
    if (r.max_children > 0) names.push_back(stageTypeName(r.type));
  }
  return names;
}

// Parses task.stages against the catalogue; knows the entities and whether task.place exists.
class StageParser {
 public:
  StageParser(Parser& p, bool has_place, size_t arm_dof) : p_(p), has_place_(has_place), arm_dof_(arm_dof) {}

  // A non-empty list of stages at `path` ("task.stages").
  void list(const YAML::Node& n, const std::string& path, std::vector<StageSpec>& out,
            const StageRule* parent = nullptr) {
    if (!n.IsSequence() || n.size() == 0) {
      const std::string got = n.IsSequence() ? "an empty list" : describe(n);
      p_.error(n.Mark(), keyName(path) + " must be a non-empty list of stages, got " + got);
      return;
    }
    if (++depth_ > kMaxDepth) {
      p_.error(n.Mark(), keyName(path) + ": stages nested deeper than " + std::to_string(kMaxDepth) + " levels");
      --depth_;
      return;
    }
    for (const YAML::Node& element : n) {
      // YAML aliases can repeat a subtree without copying it: a few lines can name 10^9 stages.
      if (++count_ > kMaxStages) {
        if (count_ == kMaxStages + 1)
          p_.error(element.Mark(), keyName(path) + ": the task has more than " + std::to_string(kMaxStages) +
                                       " stages (a YAML alias repeated?)");
        break;
      }
      StageSpec& s = out.emplace_back();
      stage(element, path + "[" + std::to_string(out.size() - 1) + "]", s, parent);
    }
    --depth_;
  }

 private:
  // " of move_relative stage 'approach'"
  static std::string ofStage(const StageSpec& s) {
    std::string out = " of ";
    out.append(s.typeName());
    out.append(" stage '");
    out.append(s.name);
    out.push_back('\'');
    return out;
  }

  void stage(const YAML::Node& n, const std::string& path, StageSpec& s, const StageRule* parent) {
    Fields f(p_, n, path);
    if (!f.isMap()) return;
    s.loc = p_.loc(n.Mark());
    const std::optional<std::string> type = f.text("type", kRequired);
    const std::optional<std::string> name = f.text("name");
    if (type) s.type = common::valueOf(kStageTypeNames, *type);
    s.name = name ? *name : type.value_or("");
    const StageRule* rule = s.type ? &stageRule(*s.type) : nullptr;
    if (type && !rule) {
      if (const PluginStageType* plugin = pluginStageType(*type)) {
        s.plugin_type = *type;
        pluginStage(f, *plugin, s);
        return;
      }
      unknownType(f, *type);
    }
    if (!rule) {
      // Unknown type: its keys cannot be checked, but children can.
      if (const auto children = f.get("children")) list(*children, f.path("children"), s.children);
      return;
    }
    checkKeys(f, *rule, s);
    checkParent(f, *rule, parent);
    properties(f, rule->props, s);
    checkExactlyOne(f, *rule, s);
    checkAtLeast(f, *rule, s);
    if (rule->needs_place && !has_place_) {
      p_.error(n.Mark(), keyName(path) + ": a " + stageTypeName(*s.type) + " stage needs 'task.place', which is not given");
    }
    if (rule->max_children > 0) children(f, *rule, s);
  }

  void unknownType(Fields& f, const std::string& type) {
    std::string message = "unknown stage type '" + type + "' in ";
    message.append(keyName(f.path("type")));
    message.append("; expected one of: ");
    message.append(common::namesOf(kStageTypeNames));
    const std::vector<std::string> plugins = pluginStageTypeNames();
    message.append(plugins.empty() ? std::string(", or a plugin's type (loaded with --plugin FILE.so)")
                                   : "; or of the plugins loaded: " + join(plugins, ", "));
    p_.error(f.get("type")->Mark(), message);
  }

  // Every stage's properties, then `props`, the required ones reported when absent.
  void properties(Fields& f, const std::vector<PropRule>& props, StageSpec& s) {
    for (const PropRule& prop : commonStageProps()) property(f, prop, s);
    for (const PropRule& prop : props) {
      if (prop.required && !f.get(prop.key)) {
        p_.error(f.node().Mark(), "missing required key " + keyName(f.path(prop.key)) + ofStage(s));
      }
      property(f, prop, s);
    }
  }

  // A plugin's type: a leaf with the properties its plugin declared.
  void pluginStage(Fields& f, const PluginStageType& type, StageSpec& s) {
    std::vector<std::string_view> keys = {"type", "name"};
    for (const PropRule& prop : commonStageProps()) keys.push_back(prop.key);
    for (const PropRule& prop : type.props) keys.push_back(prop.key);
    const Misplaced misplaced = {{"children", "is not allowed: a plugin's stage type ('" + type.name + "' of " +
                                                  type.origin + ") has no children"}};
    f.allowOnly(keys, misplaced, ofStage(s));
    properties(f, type.props, s);
  }

  void checkKeys(Fields& f, const StageRule& rule, const StageSpec& s) {
    std::vector<std::string_view> keys = {"type", "name"};
    for (const PropRule& prop : commonStageProps()) keys.push_back(prop.key);
    for (const PropRule& prop : rule.props) keys.push_back(prop.key);
    Misplaced misplaced;
    if (rule.max_children > 0) {
      keys.push_back("children");
    } else {
      std::string why = "is not allowed: a ";
      why.append(stageTypeName(rule.type));
      why.append(" stage has no children (only ");
      why.append(join(typesWithChildren(), ", "));
      why.append(" have)");
      misplaced.emplace_back("children", why);
    }
    f.allowOnly(keys, misplaced, ofStage(s));
  }

  // A type some other type lists as its only children (generate_grasps in compute_ik) stands
  // nowhere else: nothing would read it.
  void checkParent(Fields& f, const StageRule& rule, const StageRule* parent) {
    std::vector<StageType> parents;
    for (const StageRule& r : stageCatalogue()) {
      if (std::find(r.child_types.begin(), r.child_types.end(), rule.type) != r.child_types.end()) {
        parents.push_back(r.type);
      }
    }
    if (parents.empty() ||
        (parent != nullptr && std::find(parents.begin(), parents.end(), parent->type) != parents.end())) {
      return;
    }
    std::string message = f.where() + ": a " + std::string(stageTypeName(rule.type)) + " stage stands only inside " +
                          join(namesOf(parents), ", ");
    p_.error(f.node().Mark(), message);
  }

  void checkExactlyOne(Fields& f, const StageRule& rule, const StageSpec& s) {
    if (rule.exactly_one.empty()) return;
    std::vector<std::string_view> given;
    for (std::string_view key : rule.exactly_one) {
      if (f.get(key)) given.push_back(key);
    }
    if (given.size() == 1) return;
    std::string message = f.where() + " (" + stageTypeName(*s.type) + " stage '" + s.name +
                          "') must give exactly one of: " + join(rule.exactly_one, ", ");
    message.append("; got ");
    message.append(given.empty() ? std::string("none") : join(given, ", "));
    p_.error(f.node().Mark(), message);
  }

  void checkAtLeast(Fields& f, const StageRule& rule, const StageSpec& s) {
    for (const PropRule& prop : rule.props) {
      if (prop.at_least.empty()) continue;
      const auto v = s.number(std::string(prop.key));
      const auto floor = s.number(std::string(prop.at_least));
      if (!v || !floor || *v >= *floor) continue;
      std::string message = keyName(f.path(prop.key)) + " must be >= ";
      message.append(prop.at_least);
      message.append(", got " + fmtNumber(*v) + " < " + fmtNumber(*floor));
      p_.error(f.get(prop.key)->Mark(), message);
    }
  }

  void children(Fields& f, const StageRule& rule, StageSpec& s) {
    const std::optional<YAML::Node> n = f.get("children");
    if (!n) {
      p_.error(f.node().Mark(), "missing required key " + keyName(f.path("children")) + ofStage(s));
      return;
    }
    const std::string path = f.path("children");
    list(*n, path, s.children, &rule);
    if (!n->IsSequence() || n->size() == 0) return;
    if (s.children.size() > rule.max_children) {
      std::string message =
          keyName(path) + ofStage(s) + " must hold exactly " + std::to_string(rule.max_children) + " stage";
      message.append(rule.max_children == 1 ? "" : "s");
      message.append(", got " + std::to_string(s.children.size()));
      p_.error(n->Mark(), message);
    }
    if (rule.child_types.empty()) return;
    for (size_t i = 0; i < s.children.size(); ++i) {
      const StageSpec& child = s.children[i];
      const bool unknown = !child.type && child.plugin_type.empty();  // already reported
      if (unknown || (child.type && std::find(rule.child_types.begin(), rule.child_types.end(), *child.type) !=
                                        rule.child_types.end())) {
        continue;
      }
      std::string message = keyName(path + "[" + std::to_string(i) + "].type") + " is " + child.typeName() +
                            "; the child of a " + stageTypeName(*s.type) +
                            " stage must be one of: ";
      message.append(join(namesOf(rule.child_types), ", "));
      p_.error((*n)[i]["type"].Mark(), message);
    }
  }

  void property(Fields& f, const PropRule& prop, StageSpec& s) {
    const std::optional<YAML::Node> n = f.get(prop.key);
    if (!n) return;
    const std::string path = f.path(prop.key);
    std::optional<StageProperty> v = value(*n, path, prop);
    if (!v) return;
    v->loc = p_.loc(n->Mark());
    s.properties[std::string(prop.key)] = std::move(*v);
  }

  std::optional<StageProperty> value(const YAML::Node& n, const std::string& path, const PropRule& prop) {
    switch (prop.kind) {
      case PropKind::kNumber:
        if (const auto v = p_.number(n, path, prop.range)) return StageProperty{*v, {}};
        return std::nullopt;
      case PropKind::kInteger:
        if (const auto v = p_.integer(n, path, prop.range)) {
          return StageProperty{static_cast<double>(*v), {}};
        }
        return std::nullopt;
      case PropKind::kChoice:
        if (const auto v = choice(n, path, prop)) return StageProperty{*v, {}};
        return std::nullopt;
      case PropKind::kNumbers:
        if (auto v = numbers(n, path, prop)) return StageProperty{std::move(*v), {}};
        return std::nullopt;
      case PropKind::kEntities:
        if (auto v = entityList(n, path, prop.count)) return StageProperty{std::move(*v), {}};
        return std::nullopt;
    }
    return std::nullopt;
  }

  std::optional<std::string> choice(const YAML::Node& n, const std::string& path, const PropRule& prop) {
    const std::optional<std::string> v = p_.text(n, path);
    if (!v) return std::nullopt;
    if (std::find(prop.choices.begin(), prop.choices.end(), *v) != prop.choices.end()) return v;
    std::string message = keyName(path) + " must be one of: " + join(prop.choices, ", ") + "; got '" + *v + "'";
    if (!prop.note.empty()) message += " (" + std::string(prop.note) + ")";
    p_.error(n.Mark(), message);
    return std::nullopt;
  }

  std::optional<std::vector<double>> numbers(const YAML::Node& n, const std::string& path, const PropRule& prop) {
    // An arm of unknown size (its robot.names.joints is in error) takes any count.
    const size_t count = !prop.per_arm_joint ? prop.count : arm_dof_ != 0 ? arm_dof_ : n.size();
    if (!n.IsSequence() || n.size() != count) {
      const std::string got = n.IsSequence() ? std::to_string(n.size()) + " elements" : describe(n);
      const std::string what = prop.per_arm_joint ? " numbers (one per arm joint)" : " numbers";
      p_.error(n.Mark(), keyName(path) + " must be a list of " + std::to_string(count) + what + ", got " + got);
      return std::nullopt;
    }
    std::vector<double> out;
    bool ok = true;
    for (const YAML::Node& e : n) {
      const auto v = p_.number(e, path + "[" + std::to_string(out.size()) + "]", prop.range);
      out.push_back(v.value_or(0.0));
      ok = ok && v.has_value();
    }
    if (!ok) return std::nullopt;
    if (prop.nonzero && std::all_of(out.begin(), out.end(), [](double x) { return x == 0.0; })) {
      p_.error(n.Mark(), keyName(path) + " must not be all zero");
      return std::nullopt;
    }
    return out;
  }

  std::optional<std::string> entity(const YAML::Node& n, const std::string& path) {
    const std::optional<std::string> v = p_.text(n, path);
    if (!v) return std::nullopt;
    const std::vector<std::string_view>& entities = planningEntities();
    if (std::find(entities.begin(), entities.end(), *v) != entities.end()) return v;
    p_.error(n.Mark(), keyName(path) + " names no entity: '" + *v + "'; expected one of: " + join(entities, ", ") +
                           " (" + std::string(kTargetOnly) + ")");
    return std::nullopt;
  }

  std::optional<std::vector<std::string>> entityList(const YAML::Node& n, const std::string& path, size_t count) {
    if (!n.IsSequence() || n.size() != count) {
      const std::string got = n.IsSequence() ? std::to_string(n.size()) + " elements" : describe(n);
      p_.error(n.Mark(), keyName(path) + " must be a list of " + std::to_string(count) + " entities, got " + got);
      return std::nullopt;
    }
    std::vector<std::string> out;
    bool ok = true;
    for (const YAML::Node& e : n) {
      auto v = entity(e, path + "[" + std::to_string(out.size()) + "]");
      out.push_back(v.value_or(""));
      ok = ok && v.has_value();
    }
    if (!ok) return std::nullopt;
    if (count == 2 && out[0] == out[1]) {
      p_.error(n.Mark(), keyName(path) + " must name two different entities, got '" + out[0] + "' twice");
      return std::nullopt;
    }
    return out;
  }

  static constexpr std::size_t kMaxStages = 1000;  // a real task has tens
  static constexpr int kMaxDepth = 32;

  Parser& p_;
  bool has_place_;
  size_t arm_dof_;
  std::size_t count_ = 0;  // stages seen in the whole tree
  int depth_ = 0;
};

}  // namespace

void parseStageTree(common::yaml::Parser& p, const YAML::Node& n, const std::string& path, bool has_place,
                    size_t arm_dof, std::vector<StageSpec>& out) {
  StageParser(p, has_place, arm_dof).list(n, path, out);
}

}  // namespace graspsim::scenario

