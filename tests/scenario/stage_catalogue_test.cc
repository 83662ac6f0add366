// The stage catalogue (scenario/stage_catalogue.h) and the parser of stage trees written against
// it (scenario/stage_parser.h), on their own: the catalogue's rules are consistent with one another
// and with the users' documentation at StageSpec (scenario/task.h), and every rule the catalogue
// declares is enforced by parseStageTree with an error at file:line:column. The cases are
// generated from the catalogue, so that a rule added to it is checked without a new test.
// (scenario_test checks chosen messages through parseScenario; task_builder_test that every value
// the catalogue allows also builds.)
#include "scenario/stage_catalogue.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "common/yaml_diagnostics.h"
#include "scenario/stage_parser.h"
#include "support/files.h"

namespace graspsim::scenario {
namespace {

using common::yaml::join;

bool contains(const std::vector<std::string_view>& v, std::string_view x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}
bool contains(const std::vector<StageType>& v, StageType x) { return std::find(v.begin(), v.end(), x) != v.end(); }

std::vector<std::string_view> names(const std::vector<StageType>& types) {
  std::vector<std::string_view> out;
  for (StageType t : types) out.push_back(stageTypeName(t));
  return out;
}

const PropRule* findProp(const StageRule& rule, std::string_view key) {
  for (const PropRule& p : rule.props) {
    if (p.key == key) return &p;
  }
  return nullptr;
}

// The types that list `type` as their only possible children (compute_ik for generate_grasps).
std::vector<std::string_view> parentsOf(StageType type) {
  std::vector<std::string_view> out;
  for (const StageRule& r : stageCatalogue()) {
    if (contains(r.child_types, type)) out.push_back(stageTypeName(r.type));
  }
  return out;
}

std::string str(std::string_view s) { return std::string(s); }
std::string str(StageType t) { return stageTypeName(t); }

TEST(StageCatalogueRulesTest, EveryTypeHasOneRuleAndIsFoundByItsNameOnly) {
  std::set<StageType> seen;
  for (const StageRule& r : stageCatalogue()) {
    EXPECT_TRUE(seen.insert(r.type).second) << "duplicate type " << str(r.type);
    EXPECT_EQ(&stageRule(r.type), &r) << str(r.type);
    EXPECT_EQ(common::valueOf(kStageTypeNames, stageTypeName(r.type)), r.type);
  }
  EXPECT_EQ(seen.size(), kStageTypeNames.size());
  for (const char* unknown : {"", "Serial", "serial ", "compute-ik", "teleport"}) {
    EXPECT_FALSE(common::valueOf(kStageTypeNames, unknown)) << "'" << unknown << "'";
  }
}

// A rule the parser could never satisfy, or one that silently checks nothing, is a catalogue bug:
// an exactly-one key that is no property, an at_least naming no number of the stage, a child
// type that does not exist, a choice without choices, a list without a length.
TEST(StageCatalogueRulesTest, EveryRuleRefersToWhatExists) {
  std::vector<std::string_view> reserved = {"type", "name", "children"};
  for (const PropRule& p : commonStageProps()) reserved.push_back(p.key);
  for (const StageRule& r : stageCatalogue()) {
    SCOPED_TRACE(str(r.type));
    std::set<std::string_view> keys;
    for (const PropRule& p : r.props) {
      SCOPED_TRACE(str(p.key));
      EXPECT_TRUE(keys.insert(p.key).second) << "duplicate key";
      EXPECT_FALSE(contains(reserved, p.key)) << "shadows a key every stage has";
      switch (p.kind) {
        case PropKind::kChoice:
          EXPECT_FALSE(p.choices.empty());
          break;
        case PropKind::kNumbers:
          EXPECT_TRUE(p.per_arm_joint || p.count > 0);
          break;
        case PropKind::kEntities:
          EXPECT_GT(p.count, 0u);
          EXPECT_LE(p.count, planningEntities().size());
          break;
        case PropKind::kNumber:
        case PropKind::kInteger:
          EXPECT_LE(p.range.min, p.range.max);
          break;
      }
      if (!p.at_least.empty()) {
        const PropRule* floor = findProp(r, p.at_least);
        ASSERT_NE(floor, nullptr) << "at_least names no property of the stage";
        EXPECT_EQ(floor->kind, PropKind::kNumber);
        EXPECT_EQ(p.kind, PropKind::kNumber);
      }
      // A required key of an exactly-one group would forbid the others.
      EXPECT_FALSE(p.required && contains(r.exactly_one, p.key));
    }
    if (!r.exactly_one.empty()) {
      EXPECT_GE(r.exactly_one.size(), 2u) << "exactly one of one key is 'required'";
    }
    for (std::string_view k : r.exactly_one) EXPECT_NE(findProp(r, k), nullptr) << "exactly_one key " << k;
    for (StageType c : r.child_types) EXPECT_NO_THROW(stageRule(c)) << "child type " << str(c);
    if (r.max_children > 0) {
      EXPECT_GE(r.min_children, 1u);
      EXPECT_LE(r.min_children, r.max_children);
    } else {
      EXPECT_EQ(r.min_children, 0u);
      EXPECT_TRUE(r.child_types.empty());
    }
  }
  for (std::string_view e : planningEntities()) EXPECT_FALSE(e.empty());
}

// The users' reference is the comment at StageSpec: it must name every type and every key.
TEST(StageCatalogueRulesTest, TheUsersReferenceAtStageSpecNamesEveryTypeAndKey) {
  const std::string header = graspsim::testing::readText(std::string(GRASPSIM_SOURCE_DIR) + "/scenario/task.h");
  const size_t begin = header.find("// One node of a custom stage tree");
  const size_t end = header.find("struct StageSpec {");
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  const std::string reference = header.substr(begin, end - begin);
  for (const StageRule& r : stageCatalogue()) {
    // A type starts its entry ("//   move_to   ...") or is one of a list ("serial, alternatives").
    const bool listed = reference.find("//   " + str(r.type) + " ") != std::string::npos ||
                        reference.find("//   " + str(r.type) + ",") != std::string::npos ||
                        reference.find(", " + str(r.type)) != std::string::npos;
    EXPECT_TRUE(listed) << str(r.type);
    for (const PropRule& p : r.props) {
      EXPECT_NE(reference.find(str(p.key)), std::string::npos) << str(r.type) << "." << p.key;
      for (std::string_view c : p.choices) EXPECT_NE(reference.find(str(c)), std::string::npos) << p.key << ": " << c;
    }
  }
  for (const PropRule& p : commonStageProps()) EXPECT_NE(reference.find(str(p.key)), std::string::npos) << p.key;
  for (std::string_view e : planningEntities()) EXPECT_NE(reference.find(str(e)), std::string::npos) << e;
}

// ---- parseStageTree against the catalogue --------------------------------------------------

constexpr const char* kFile = "tree.yaml";

struct Parsed {
  std::vector<StageSpec> stages;
  std::vector<std::string> errors;
};

// `line` is the one stage of the tree, on line 2 of the file ("stages:" is line 1).
Parsed parse(const std::string& line, bool has_place = true, size_t arm_dof = 6) {
  const std::string text = "stages:\n" + line + "\n";
  common::yaml::Parser p(kFile, text);
  const YAML::Node root = common::yaml::loadOneDocument(text);
  Parsed out;
  parseStageTree(p, root["stages"], "task.stages", has_place, arm_dof, out.stages);
  out.errors = p.sortedErrors();
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// One value the rule allows.
std::string validValue(const PropRule& p, size_t arm_dof) {
  switch (p.kind) {
    case PropKind::kNumber:
    case PropKind::kInteger:
      for (double v : {0.5, 1.0, 2.0, 10.0}) {
        if (p.range.contains(v) && (p.kind == PropKind::kNumber || v == std::floor(v))) return fmt(v);
      }
      ADD_FAILURE() << p.key << ": no example value in " << p.range.str();
      return "0";
    case PropKind::kChoice:
      return str(p.choices.front());
    case PropKind::kNumbers: {
      const size_t n = p.per_arm_joint ? arm_dof : p.count;
      std::vector<std::string> ones(n, "1");
      return "[" + join(ones, ", ") + "]";
    }
    case PropKind::kEntities: {
      std::vector<std::string_view> names(planningEntities().begin(), planningEntities().begin() + p.count);
      return "[" + join(names, ", ") + "]";
    }
  }
  return "";
}

using Props = std::vector<std::pair<std::string, std::string>>;

// The smallest stage of the rule: its required keys, the first key of an exactly-one group, and
// as few children as it must have (the first allowed child type at its smallest).
std::string minimalStage(const StageRule& r, size_t arm_dof = 6, const Props& extra = {}, const std::string& omit = "");

std::string render(const StageRule& r, const Props& props, const std::string& children) {
  std::string out = "{type: " + str(r.type);
  for (const auto& [k, v] : props) out += ", " + k + ": " + v;
  if (!children.empty()) out += ", children: " + children;
  return out + "}";
}

Props minimalProps(const StageRule& r, size_t arm_dof) {
  Props props;
  for (const PropRule& p : r.props) {
    if (p.required || (!r.exactly_one.empty() && p.key == r.exactly_one.front())) {
      props.emplace_back(str(p.key), validValue(p, arm_dof));
    }
  }
  return props;
}

std::string minimalChildren(const StageRule& r, size_t arm_dof) {
  if (r.max_children == 0) return "";
  const StageRule& child = stageRule(r.child_types.empty() ? StageType::kCurrentState : r.child_types.front());
  std::vector<std::string> kids(r.min_children, minimalStage(child, arm_dof));
  return "[" + join(kids, ", ") + "]";
}

std::string minimalStage(const StageRule& r, size_t arm_dof, const Props& extra, const std::string& omit) {
  Props props = minimalProps(r, arm_dof);
  props.erase(std::remove_if(props.begin(), props.end(), [&](const auto& p) { return p.first == omit; }), props.end());
  for (const auto& e : extra) {
    auto it = std::find_if(props.begin(), props.end(), [&](const auto& p) { return p.first == e.first; });
    if (it != props.end()) {
      it->second = e.second;
    } else {
      props.push_back(e);
    }
  }
  return render(r, props, minimalChildren(r, arm_dof));
}

// A stage of the rule where it may stand: a child-only type inside its first parent. `stage` is
// the rule's stage; returns the tree's one line and sets `path` to the stage's key path.
std::string placed(const StageRule& r, const std::string& stage, std::string& path) {
  const std::vector<std::string_view> parents = parentsOf(r.type);
  if (parents.empty()) {
    path = "task.stages[0]";
    return "  - " + stage;
  }
  path = "task.stages[0].children[0]";
  return "  - {type: " + str(parents.front()) + ", children: [" + stage + "]}";
}

// "tree.yaml:2:<column of `what` in the line>: error: "
std::string at(const std::string& line, const std::string& what, size_t from = 0) {
  const size_t col = line.find(what, from);
  EXPECT_NE(col, std::string::npos) << what << " in " << line;
  return std::string(kFile) + ":2:" + std::to_string(col + 1) + ": error: ";
}

// The column of the stage's own map in the line: a child-only stage is its parent's first child.
size_t stageColumn(const StageRule& r, const std::string& line) {
  return parentsOf(r.type).empty() ? line.find('{') : line.find('{', line.find("children: [") + 11);
}

TEST(StageTreeParserTest, TheSmallestStageOfEveryTypeParsesToItsSpec) {
  for (const StageRule& r : stageCatalogue()) {
    SCOPED_TRACE(str(r.type));
    std::string path;
    const std::string line = placed(r, minimalStage(r), path);
    const Parsed got = parse(line);
    ASSERT_TRUE(got.errors.empty()) << line << "\n" << joined(got.errors);
    ASSERT_EQ(got.stages.size(), 1u);
    const StageSpec& s = parentsOf(r.type).empty() ? got.stages[0] : got.stages[0].children.at(0);
    EXPECT_EQ(s.type, r.type);
    EXPECT_EQ(s.name, str(r.type));  // no name: the type
    EXPECT_EQ(s.children.size(), r.min_children);
    std::set<std::string> want, have;
    for (const auto& [k, v] : minimalProps(r, 6)) want.insert(k);
    for (const auto& [k, v] : s.properties) have.insert(k);
    EXPECT_EQ(have, want);
    EXPECT_EQ(s.loc.str(), std::string(kFile) + ":2:" + std::to_string(stageColumn(r, line) + 1));
  }
}

// Every type refuses a key it does not have, at the key, listing the keys it has.
TEST(StageTreeParserTest, AnUnknownKeyOfAnyTypeIsAnErrorListingItsKeys) {
  for (const StageRule& r : stageCatalogue()) {
    SCOPED_TRACE(str(r.type));
    std::string path;
    const std::string line = placed(r, minimalStage(r, 6, {{"colour", "red"}}), path);
    const Parsed got = parse(line);
    ASSERT_EQ(got.errors.size(), 1u) << line << "\n" << joined(got.errors);
    std::vector<std::string_view> keys = {"type", "name"};
    for (const PropRule& p : commonStageProps()) keys.push_back(p.key);
    for (const PropRule& p : r.props) keys.push_back(p.key);
    if (r.max_children > 0) keys.push_back("children");
    EXPECT_EQ(got.errors[0], at(line, "colour") + "unknown key '" + path + ".colour' of " + str(r.type) + " stage '" +
                                 str(r.type) + "'; expected one of: " + join(keys, ", "));
  }
}

TEST(StageTreeParserTest, EveryRequiredKeyIsRequiredAtTheStage) {
  int required = 0;
  for (const StageRule& r : stageCatalogue()) {
    for (const PropRule& p : r.props) {
      if (!p.required) continue;
      SCOPED_TRACE(str(r.type) + "." + str(p.key));
      ++required;
      std::string path;
      const std::string line = placed(r, minimalStage(r, 6, {}, str(p.key)), path);
      const Parsed got = parse(line);
      ASSERT_EQ(got.errors.size(), 1u) << line << "\n" << joined(got.errors);
      EXPECT_EQ(got.errors[0], std::string(kFile) + ":2:" + std::to_string(stageColumn(r, line) + 1) +
                                   ": error: missing required key '" + path + "." + str(p.key) + "' of " + str(r.type) +
                                   " stage '" + str(r.type) + "'");
    }
  }
  EXPECT_GE(required, 4);  // gripper.width, move_relative's direction and distances
}

TEST(StageTreeParserTest, AValueOutsideItsRuleIsAnErrorAtTheValue) {
  int checked = 0;
  for (const StageRule& r : stageCatalogue()) {
    std::vector<PropRule> props = r.props;
    props.insert(props.end(), commonStageProps().begin(), commonStageProps().end());
    for (const PropRule& p : props) {
      SCOPED_TRACE(str(r.type) + "." + str(p.key));
      std::string bad, message;
      const std::string key = str(p.key);
      switch (p.kind) {
        case PropKind::kChoice:
          bad = "not_a_choice";
          message = "must be one of: " + join(p.choices, ", ") + "; got 'not_a_choice'" +
                    (p.note.empty() ? "" : " (" + str(p.note) + ")");
          break;
        case PropKind::kNumber:
        case PropKind::kInteger:
          if (!std::isfinite(p.range.min)) continue;
          bad = fmt(p.range.min_open ? p.range.min : p.range.min - 1);
          message = "must be " + p.range.str() + ", got " + bad;
          break;
        case PropKind::kNumbers: {
          const size_t n = (p.per_arm_joint ? 6 : p.count) + 1;
          bad = "[" + join(std::vector<std::string>(n, "1"), ", ") + "]";
          message = "must be a list of " + std::to_string(n - 1) + " numbers" +
                    (p.per_arm_joint ? " (one per arm joint)" : "") + ", got " + std::to_string(n) + " elements";
          break;
        }
        case PropKind::kEntities:
          bad = "[" + str(planningEntities().front()) + ", " + str(planningEntities().front()) + "]";
          message = "must name two different entities, got '" + str(planningEntities().front()) + "' twice";
          if (p.count != 2) continue;
          break;
      }
      ++checked;
      std::string path;
      // A key of an exactly-one group stands in for the group's first key.
      const std::string omit =
          contains(r.exactly_one, p.key) && r.exactly_one.front() != p.key ? str(r.exactly_one.front()) : "";
      const std::string line = placed(r, minimalStage(r, 6, {{key, bad}}, omit), path);
      const Parsed got = parse(line);
      ASSERT_EQ(got.errors.size(), 1u) << line << "\n" << joined(got.errors);
      const size_t key_at = line.find(key + ": ");
      EXPECT_EQ(got.errors[0], at(line, bad, key_at) + "'" + path + "." + key + "' " + message) << line;
    }
  }
  EXPECT_GE(checked, 15);
}

// max_distance >= min_distance: a property below the one it must reach is an error at its value.
TEST(StageTreeParserTest, APropertyBelowItsFloorPropertyIsAnError) {
  int checked = 0;
  for (const StageRule& r : stageCatalogue()) {
    for (const PropRule& p : r.props) {
      if (p.at_least.empty()) continue;
      SCOPED_TRACE(str(r.type) + "." + str(p.key));
      ++checked;
      std::string path;
      const std::string line = placed(r, minimalStage(r, 6, {{str(p.at_least), "0.75"}, {str(p.key), "0.5"}}), path);
      const Parsed got = parse(line);
      ASSERT_EQ(got.errors.size(), 1u) << line << "\n" << joined(got.errors);
      EXPECT_EQ(got.errors[0], at(line, "0.5", line.find(str(p.key) + ": ")) + "'" + path + "." + str(p.key) +
                                   "' must be >= " + str(p.at_least) + ", got 0.5 < 0.75");
      // Equal is enough.
      EXPECT_TRUE(
          parse(placed(r, minimalStage(r, 6, {{str(p.at_least), "0.5"}, {str(p.key), "0.5"}}), path)).errors.empty());
    }
  }
  EXPECT_GE(checked, 1);
}

TEST(StageTreeParserTest, ExactlyOneOfAGroupIsEnforcedForEveryGroup) {
  for (const StageRule& r : stageCatalogue()) {
    if (r.exactly_one.empty()) continue;
    SCOPED_TRACE(str(r.type));
    std::string path;
    // None: the group's first key taken out.
    const std::string none = placed(r, minimalStage(r, 6, {}, str(r.exactly_one.front())), path);
    const Parsed got_none = parse(none);
    ASSERT_EQ(got_none.errors.size(), 1u) << joined(got_none.errors);
    const std::string head = std::string(kFile) + ":2:" + std::to_string(stageColumn(r, none) + 1) + ": error: '" +
                             path + "' (" + str(r.type) + " stage '" + str(r.type) +
                             "') must give exactly one of: " + join(r.exactly_one, ", ") + "; got ";
    EXPECT_EQ(got_none.errors[0], head + "none");
    // Two: the first and the last key.
    const PropRule& last = *findProp(r, r.exactly_one.back());
    const std::string two = placed(r, minimalStage(r, 6, {{str(last.key), validValue(last, 6)}}), path);
    const Parsed got_two = parse(two);
    ASSERT_EQ(got_two.errors.size(), 1u) << joined(got_two.errors);
    EXPECT_EQ(got_two.errors[0], head + str(r.exactly_one.front()) + ", " + str(r.exactly_one.back()));
  }
}

TEST(StageTreeParserTest, ChildrenAreAllowedOnlyWhereAndAsTheCatalogueSays) {
  for (const StageRule& r : stageCatalogue()) {
    SCOPED_TRACE(str(r.type));
    std::string path;
    if (r.max_children == 0) {
      const std::string line = placed(r, minimalStage(r, 6, {{"children", "[{type: current_state}]"}}), path);
      const Parsed got = parse(line);
      ASSERT_EQ(got.errors.size(), 1u) << joined(got.errors);
      EXPECT_NE(got.errors[0].find(at(line, "children", stageColumn(r, line)) + "'" + path +
                                   ".children' is not allowed: a " + str(r.type) + " stage has no children"),
                std::string::npos)
          << got.errors[0];
      continue;
    }
    // None: the key is required.
    const std::string bare = "  - " + render(r, minimalProps(r, 6), "");
    const Parsed got_bare = parse(bare);
    ASSERT_EQ(got_bare.errors.size(), 1u) << joined(got_bare.errors);
    EXPECT_EQ(got_bare.errors[0], at(bare, "{") + "missing required key 'task.stages[0].children' of " + str(r.type) +
                                      " stage '" + str(r.type) + "'");
    if (r.max_children != kUnbounded) {
      const StageRule& child = stageRule(r.child_types.empty() ? StageType::kCurrentState : r.child_types.front());
      std::vector<std::string> kids(r.max_children + 1, minimalStage(child));
      const std::string line = "  - " + render(r, minimalProps(r, 6), "[" + join(kids, ", ") + "]");
      const Parsed got = parse(line);
      ASSERT_EQ(got.errors.size(), 1u) << joined(got.errors);
      EXPECT_NE(got.errors[0].find("must hold exactly " + std::to_string(r.max_children) + " stage"), std::string::npos)
          << got.errors[0];
    }
    if (!r.child_types.empty()) {
      // A type outside child_types (current_state never is one) is refused at the child's type.
      ASSERT_FALSE(contains(r.child_types, StageType::kCurrentState));
      const std::string line = "  - " + render(r, minimalProps(r, 6), "[{type: current_state}]");
      const Parsed got = parse(line);
      ASSERT_EQ(got.errors.size(), 1u) << joined(got.errors);
      EXPECT_EQ(got.errors[0], at(line, "current_state") +
                                   "'task.stages[0].children[0].type' is current_state; the "
                                   "child of a " +
                                   str(r.type) + " stage must be one of: " + join(names(r.child_types), ", "));
    }
  }
}

// A child-only type (generate_grasps) anywhere but in its parent would be built by nothing.
TEST(StageTreeParserTest, AChildOnlyTypeOutsideItsParentIsAnError) {
  int child_only = 0;
  for (const StageRule& r : stageCatalogue()) {
    const std::vector<std::string_view> parents = parentsOf(r.type);
    if (parents.empty()) continue;
    SCOPED_TRACE(str(r.type));
    ++child_only;
    for (const std::string& line :
         {"  - " + minimalStage(r), "  - {type: serial, children: [" + minimalStage(r) + "]}"}) {
      const Parsed got = parse(line);
      ASSERT_EQ(got.errors.size(), 1u) << line << "\n" << joined(got.errors);
      EXPECT_NE(got.errors[0].find("a " + str(r.type) + " stage stands only inside " + join(parents, ", ")),
                std::string::npos)
          << got.errors[0];
    }
  }
  EXPECT_GE(child_only, 2);
}

TEST(StageTreeParserTest, AnUnknownTypeIsAnErrorAtItsValueAndItsChildrenAreStillChecked) {
  const std::string line = "  - {type: teleport, children: [{type: gripper}]}";
  const Parsed got = parse(line);
  ASSERT_EQ(got.errors.size(), 2u) << joined(got.errors);
  std::vector<std::string_view> types;
  for (const StageRule& r : stageCatalogue()) types.push_back(stageTypeName(r.type));
  EXPECT_EQ(got.errors[0], at(line, "teleport") +
                               "unknown stage type 'teleport' in 'task.stages[0].type'; "
                               "expected one of: " +
                               join(types, ", ") + ", or a plugin's type (loaded with --plugin FILE.so)");
  EXPECT_EQ(got.errors[1], at(line, "{type: gripper}") +
                               "missing required key 'task.stages[0].children[0].width' of gripper stage 'gripper'");
}

// parseStageTree's two facts about the scenario: the arm's joint count sizes every joint list,
// and a stage that needs task.place is refused without one.
TEST(StageTreeParserTest, JointListsHaveTheArmsJointCountAndPlacesNeedTaskPlace) {
  for (const StageRule& r : stageCatalogue()) {
    for (const PropRule& p : r.props) {
      if (!p.per_arm_joint) continue;
      SCOPED_TRACE(str(r.type) + "." + str(p.key));
      const std::string seven = "[0, 0, 0, 0, 0, 0, 0]";
      std::string path;
      // Given as the group's key (the first key is taken out of its exactly-one group).
      std::string omit =
          contains(r.exactly_one, p.key) && r.exactly_one.front() != p.key ? str(r.exactly_one.front()) : "";
      const std::string line = placed(r, minimalStage(r, 7, {{str(p.key), seven}}, omit), path);
      EXPECT_TRUE(parse(line, true, 7).errors.empty()) << line << "\n" << joined(parse(line, true, 7).errors);
      const Parsed six = parse(line, true, 6);
      ASSERT_EQ(six.errors.size(), 1u) << joined(six.errors);
      EXPECT_NE(six.errors[0].find("'" + path + "." + str(p.key) +
                                   "' must be a list of 6 numbers (one per arm joint), got 7 elements"),
                std::string::npos)
          << six.errors[0];
      ASSERT_EQ(parse(line, true, 7).stages.size(), 1u);
      EXPECT_EQ(parse(line, true, 7).stages[0].vec(str(p.key)), std::vector<double>(7, 0.0));
    }
  }
  for (const StageRule& r : stageCatalogue()) {
    if (!r.needs_place) continue;
    SCOPED_TRACE(str(r.type));
    std::string path;
    const std::string line = placed(r, minimalStage(r), path);
    EXPECT_TRUE(parse(line, true).errors.empty());
    const Parsed without = parse(line, false);
    ASSERT_EQ(without.errors.size(), 1u) << joined(without.errors);
    EXPECT_EQ(without.errors[0], std::string(kFile) + ":2:" + std::to_string(stageColumn(r, line) + 1) + ": error: '" +
                                     path + "': a " + str(r.type) + " stage needs 'task.place', which is not given");
  }
}

}  // namespace
}  // namespace graspsim::scenario
