// A plugin's episode observers as a scenario names them (`observers: [NAME]`): their metrics in
// result.json and in a batch's records (the same at 1 and 2 workers), names nothing registered,
// and observers that throw or answer a NaN. Real episodes of scenarios/pick_cylinder.yaml.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_run.h"
#include "support/files.h"

namespace {

namespace fs = std::filesystem;
using graspsim::testing::CliRun;
using graspsim::testing::runCli;
using nlohmann::json;

const std::string kPlugin = GRASPSIM_TEST_PLUGIN;

class PluginObserverTest : public graspsim::testing::TempDirTest {
 protected:
  // scenarios/pick_cylinder.yaml with `observers: LIST`, as NAME.yaml; the line of the list in
  // `line`.
  std::string scenario(const std::string& name, const std::string& list, int* line = nullptr) const {
    std::string text = graspsim::testing::readText("scenarios/pick_cylinder.yaml");
    const std::string models = "../models/";
    text.replace(text.find(models), models.size(), std::string(GRASPSIM_SOURCE_DIR) + "/models/");
    text.replace(text.find("name: pick_cylinder"), 19, "name: " + name);
    if (line != nullptr) *line = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 2;
    return write(name + ".yaml", text + "\nobservers: " + list + "\n");
  }
  CliRun run(const std::string& file, const std::string& out) const {
    return runCli("run " + file + " --seed 1 --plugin " + kPlugin + " --out " + (dir_ / out).string());
  }
  json result(const std::string& out) const {
    return json::parse(graspsim::testing::readText(dir_ / out / "result.json"));
  }
  std::map<std::string, json> records(const std::string& out) const {
    std::map<std::string, json> got;
    std::ifstream in(dir_ / out / "episodes.jsonl");
    for (std::string line; std::getline(in, line);) {
      json r = json::parse(line);
      for (const char* k : {"wall_time_s", "timings_ms", "stage_ms", "dir"}) r.erase(k);
      got[std::to_string(r["seed"].get<int>())] = r;
    }
    return got;
  }
};

TEST_F(PluginObserverTest, AnObserversMetricsLandUnderPluginsAndMatchWhatTheEpisodeDid) {
  const CliRun r = run(scenario("speed", "[test_tcp_speed]"), "out");
  ASSERT_EQ(r.exitCode(), 0) << r.output;
  const json j = result("out");
  ASSERT_TRUE(j.contains("plugins")) << j.dump();
  const json m = j["plugins"]["test_tcp_speed"];
  // The arm moved, at most at the joints' speed limits; one look every 10 control steps of 1 ms.
  EXPECT_GT(m["max_tcp_speed_mps"].get<double>(), 0.05) << m;
  EXPECT_LT(m["max_tcp_speed_mps"].get<double>(), 3.0) << m;
  EXPECT_NEAR(m["looks"].get<double>(), j["sim_time_s"].get<double>() * 100, 2) << m;
  EXPECT_EQ(m["stages"].get<double>(), static_cast<double>(j["stages"].size())) << m;
  EXPECT_EQ(m["success"], 1);
  EXPECT_GT(m["target_z_m"].get<double>(), 0.1) << "the can ends lifted above the table: " << m;
  // Without observers, result.json has no "plugins": the records of scenarios that name none stay.
  const CliRun plain = runCli("run scenarios/pick_cylinder.yaml --seed 1 --out " + (dir_ / "plain").string());
  ASSERT_EQ(plain.exitCode(), 0) << plain.output;
  EXPECT_FALSE(result("plain").contains("plugins"));
  EXPECT_EQ(result("plain")["metrics"], j["metrics"]) << "an observer changes nothing of the episode";
}

TEST_F(PluginObserverTest, ABatchRecordsTheMetricsTheSameAtOneAndTwoWorkers) {
  const std::string file = scenario("speed", "[test_tcp_speed]");
  for (const std::string workers : {"1", "2"}) {
    std::string out = "w";
    out += workers;
    const CliRun r = runCli("batch " + file + " --seeds 1-2 --workers " + workers + " --quiet --plugin " + kPlugin +
                            " --out " + (dir_ / out).string());
    ASSERT_EQ(r.exitCode(), 0) << r.output;
  }
  const std::map<std::string, json> one = records("w1"), two = records("w2");
  ASSERT_EQ(one.size(), 2u);
  EXPECT_EQ(one, two);
  EXPECT_GT(one.at("1")["plugins"]["test_tcp_speed"]["looks"].get<double>(), 100) << one.at("1");
}

TEST_F(PluginObserverTest, NamesNothingRegisteredAndNamesTwiceAreExitTwoAtTheirLine) {
  int line = 0;
  const std::string unknown = scenario("unknown", "[test_tcp_speed, nobody]", &line);
  const CliRun r = run(unknown, "unknown");
  EXPECT_EQ(r.exitCode(), 2) << r.output;
  EXPECT_NE(r.output.find(unknown + ":" + std::to_string(line) + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'observers[1]': no observer is registered as 'nobody' (registered: test_observer_crashes, "
                          "test_observer_nan, test_observer_throws, test_tcp_speed)"),
            std::string::npos)
      << r.output;
  const CliRun twice = run(scenario("twice", "[test_tcp_speed, test_tcp_speed]"), "twice");
  EXPECT_EQ(twice.exitCode(), 2) << twice.output;
  EXPECT_NE(twice.output.find("the observer 'test_tcp_speed' is named twice"), std::string::npos) << twice.output;
  const CliRun empty = run(scenario("empty", "[]"), "empty");
  EXPECT_EQ(empty.exitCode(), 2) << empty.output;
  EXPECT_NE(empty.output.find("'observers' must be a list of 1 to 16 observer names"), std::string::npos) << empty.output;
}

TEST_F(PluginObserverTest, AnObserverThatThrowsOrAnswersANaNIsAPluginErrorOfTheObserverLayer) {
  const std::string origin = fs::canonical(kPlugin).string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"test_observer_throws",
       "the observer 'test_observer_throws' (of " + origin + ") threw: the metrics database is down"},
      {"test_observer_nan", "the observer 'test_observer_nan' (of " + origin + ") answered the metric 'bad' = nan"},
  };
  for (const auto& [name, want] : cases) {
    const CliRun r = run(scenario(name, "[test_tcp_speed, " + name + "]"), name);
    EXPECT_EQ(r.exitCode(), 1) << r.output;
    const json j = result(name);
    EXPECT_EQ(j["outcome"], "plugin_error") << name;
    EXPECT_EQ(j["failure"]["layer"], "observer") << name;
    EXPECT_EQ(j["failure"]["reason"], "plugin_error") << name;
    const std::string message = j["message"].get<std::string>();
    EXPECT_NE(message.find(want), std::string::npos) << message;
    EXPECT_NE(message.find("the episode itself ended success"), std::string::npos) << message;
    // The other observer's metrics are kept.
    EXPECT_EQ(j["plugins"]["test_tcp_speed"]["success"], 1) << j["plugins"];
  }
}

TEST_F(PluginObserverTest, AnObserverThatCrashesInAControlStepEndsRunByItsSignalNamingIt) {
  const CliRun r = run(scenario("crashes", "[test_observer_crashes]"), "crashes");
  EXPECT_EQ(r.exitCode(), 128 + SIGSEGV) << r.output;  // the shell's code of a death by a signal
  EXPECT_NE(r.output.find("graspsim: crashed in plugin " + fs::canonical(kPlugin).string() +
                          " (observer 'test_observer_crashes')"),
            std::string::npos)
      << r.output;
}

}  // namespace
