// A plugin's stage types in custom task trees (graspsim run --plugin FILE.so): a propagating
// stage that shakes the lifted object, a generator and a connecting stage that take the arm to a
// pose on the way to the grasp, their properties checked at file:line, and stages that throw or
// answer garbage. Real episodes of scenarios/custom_pick.yaml.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_run.h"
#include "support/files.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using graspsim::testing::CliRun;
using graspsim::testing::runCli;

const std::string kPlugin = GRASPSIM_TEST_PLUGIN;

class PluginStageTest : public graspsim::testing::TempDirTest {
 protected:
  // scenarios/custom_pick.yaml with `after_lift` appended to its stages (after the grasp) and
  // `before_grasp` put before its connect, as NAME.yaml; returns the path and, in `line`, the
  // line of the first added stage.
  std::string scenario(const std::string& name, const std::string& after_lift, const std::string& before_grasp = "",
                       int* line = nullptr) const {
    std::string text = graspsim::testing::readText("scenarios/custom_pick.yaml");
    const std::string models = "../models/";
    text.replace(text.find(models), models.size(), std::string(GRASPSIM_SOURCE_DIR) + "/models/");
    const std::string connect = "    - type: connect";
    text.insert(text.find(connect), before_grasp);
    text.insert(text.find("\nsuccess:"), after_lift);
    const std::string& first = before_grasp.empty() ? after_lift : before_grasp;
    if (line != nullptr) {
      const std::string head = text.substr(0, text.find(first.substr(first.find_first_not_of('\n'))));
      *line = static_cast<int>(std::count(head.begin(), head.end(), '\n')) + 1;
    }
    return write(name + ".yaml", text);
  }
  CliRun run(const std::string& file, int seed, const std::string& out, bool plugin = true) const {
    return runCli("run " + file + " --seed " + std::to_string(seed) + (plugin ? " --plugin " + kPlugin : "") +
                  " --out " + (dir_ / out).string());
  }
  json result(const std::string& out) const {
    return json::parse(graspsim::testing::readText(dir_ / out / "result.json"));
  }
  // The planning report's stage named `name` (a depth-first search of the tree), or null.
  static json reported(const json& node, const std::string& name) {
    if (node["name"] == name) return node;
    for (const json& c : node["children"]) {
      if (json found = reported(c, name); !found.is_null()) return found;
    }
    return nullptr;
  }
  // The executed stage named `name`, or null.
  static json executed(const json& result, const std::string& name) {
    for (const json& s : result["stages"]) {
      if (s["name"] == name) return s;
    }
    return nullptr;
  }
};

TEST_F(PluginStageTest, APropagatingStageShakesTheLiftedObjectAndItStaysHeld) {
  const std::string file = scenario("shake", "\n    - {type: test_shake, name: shake, angle: 0.6, times: 2}\n");
  const CliRun r = run(file, 1, "out");
  ASSERT_EQ(r.exitCode(), 0) << r.output;
  const json j = result("out");
  EXPECT_EQ(j["outcome"], "success");
  const json shake = executed(j, "shake");
  ASSERT_FALSE(shake.is_null()) << j["stages"];
  EXPECT_TRUE(shake["ok"].get<bool>());
  // 4 x 0.6 rad of the wrist at a fifth of its limits takes time: the motion was really executed.
  EXPECT_GT(shake["end_s"].get<double>() - shake["start_s"].get<double>(), 0.5) << shake;
  const json report = reported(j["task"], "shake");
  EXPECT_EQ(report["type"], "PropagatingForward") << report;
  EXPECT_GT(report["solutions"].get<int>(), 0) << report;
  // The same seed without the shake: the object is lifted by the same grasp, no stage more.
  const CliRun plain = run("scenarios/custom_pick.yaml", 1, "plain", false);
  ASSERT_EQ(plain.exitCode(), 0) << plain.output;
  EXPECT_EQ(result("plain")["stages"].size() + 1, j["stages"].size());
}

TEST_F(PluginStageTest, AGeneratorAndAConnectingStageTakeTheArmToAPoseOnTheWayToTheGrasp) {
  const std::string before =
      "    - {type: test_line, name: to the pose}\n"
      "    - {type: test_pose, name: the pose, joints: [0.3, -1.4, 1.5, -1.7, -1.5708, 0]}\n";
  const CliRun r = run(scenario("pose", "", before), 1, "out");
  ASSERT_EQ(r.exitCode(), 0) << r.output;
  const json j = result("out");
  EXPECT_EQ(j["outcome"], "success");
  const json line = executed(j, "to the pose");
  ASSERT_FALSE(line.is_null()) << j["stages"];
  EXPECT_GT(line["end_s"].get<double>(), line["start_s"].get<double>());
  EXPECT_EQ(reported(j["task"], "the pose")["type"], "Generator");
  EXPECT_EQ(reported(j["task"], "the pose")["solutions"], 1);
  EXPECT_EQ(reported(j["task"], "to the pose")["type"], "Connecting");
  // The arm went to the pose first, then on to the grasp.
  ASSERT_GE(j["stages"].size(), 3u);
  EXPECT_EQ(j["stages"][1]["name"], "to the pose");
  EXPECT_EQ(j["stages"][2]["name"], "move to grasp");
}

TEST_F(PluginStageTest, PropertiesAreCheckedAtTheirLineAgainstWhatThePluginDeclared) {
  struct Case {
    std::string stage, want;
  };
  const std::vector<Case> cases = {
      {"{type: test_shake, angle: 2}", "'task.stages[4].angle' must be"},
      {"{type: test_shake}", "missing required key 'task.stages[4].angle' of test_shake stage 'test_shake'"},
      {"{type: test_shake, angle: 0.5, times: 1.5}", "'task.stages[4].times'"},
      {"{type: test_shake, angle: 0.5, speed: 3}", "speed"},
      {"{type: test_shake, angle: 0.5, children: [{type: current_state}]}", "has no children"},
      {"{type: test_pose, joints: [1, 2]}", "must be a list of 6 numbers (one per arm joint)"},
  };
  for (const Case& c : cases) {
    int line = 0;
    const std::string file = scenario("bad", "\n    - " + c.stage + "\n", "", &line);
    const CliRun r = run(file, 1, "bad");
    EXPECT_EQ(r.exitCode(), 2) << c.stage << "\n" << r.output;
    EXPECT_NE(r.output.find(file + ":" + std::to_string(line) + ":"), std::string::npos) << c.stage << "\n" << r.output;
    EXPECT_NE(r.output.find(c.want), std::string::npos) << c.stage << "\n" << r.output;
  }
  // Without the plugin the type is unknown, and the message says where such types come from.
  const CliRun r = run(scenario("unloaded", "\n    - {type: test_shake, angle: 0.5}\n"), 1, "unloaded", false);
  EXPECT_EQ(r.exitCode(), 2) << r.output;
  EXPECT_NE(r.output.find("unknown stage type 'test_shake'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--plugin FILE.so"), std::string::npos) << r.output;
}

TEST_F(PluginStageTest, AStageThatThrowsOrAnswersGarbageIsAPluginErrorOfThePlanningLayer) {
  const std::string origin = fs::canonical(kPlugin).string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"test_stage_throws", "stage 'bad': the stage type 'test_stage_throws' (of " + origin +
                                ") threw: the stage's model is missing"},
      {"test_stage_nan", "stage 'bad': the stage type 'test_stage_nan' (of " + origin +
                             ") answered a motion whose waypoint 1 has joint 1 is nan"},
  };
  for (const auto& [type, want] : cases) {
    const CliRun r = run(scenario(type, "\n    - {type: " + type + ", name: bad}\n"), 1, type);
    EXPECT_EQ(r.exitCode(), 1) << r.output;
    const json j = result(type);
    EXPECT_EQ(j["outcome"], "plugin_error") << type;
    EXPECT_EQ(j["failure"]["layer"], "planning") << type;
    EXPECT_EQ(j["failure"]["reason"], "plugin_error") << type;
    EXPECT_EQ(j["failure"]["stage"], "bad") << type;
    EXPECT_NE(j["message"].get<std::string>().find(want), std::string::npos) << j["message"];
    EXPECT_TRUE(j["stages"].empty()) << "nothing executed: " << j["stages"];
  }
}

}  // namespace
