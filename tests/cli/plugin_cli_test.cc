// Plugins as a user loads them (graspsim run|perceive|batch --plugin FILE.so): generators that
// wrap the built-in one, propose nothing, throw, crash or hang; a detector that wraps the built-in
// one; and the files that must be refused. Real episodes of scenarios/pick_cylinder.yaml.
#include <gtest/gtest.h>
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
using nlohmann::json;

using graspsim::testing::CliRun;
using graspsim::testing::runCli;

const std::string kPlugin = GRASPSIM_TEST_PLUGIN;
std::string badPlugin(int n) { return std::string(GRASPSIM_BAD_PLUGIN_DIR) + "/libgraspsim_bad_plugin_" + std::to_string(n) + ".so"; }

std::map<std::string, json> records(const fs::path& dir) {
  std::map<std::string, json> out;
  std::ifstream in(dir / "episodes.jsonl");
  for (std::string line; std::getline(in, line);) {
    json r = json::parse(line);
    for (const char* k : {"wall_time_s", "timings_ms", "stage_ms"}) r.erase(k);
    out[r["scenario"].get<std::string>() + "#" + std::to_string(r["seed"].get<int>())] = r;
  }
  return out;
}

class PluginCliTest : public graspsim::testing::TempDirTest {
 protected:
  // scenarios/pick_cylinder.yaml with a perception section naming `key: value`, as NAME.yaml.
  std::string scenario(const std::string& name, const std::string& key, const std::string& value) const {
    std::string text = graspsim::testing::readText("scenarios/pick_cylinder.yaml");
    const std::string models = "../models/";
    text.replace(text.find(models), models.size(), std::string(GRASPSIM_SOURCE_DIR) + "/models/");
    text.replace(text.find("name: pick_cylinder"), 19, "name: " + name);
    return write(name + ".yaml", text + "\nperception:\n  " + key + ": " + value + "\n");
  }
  json result(const std::string& out) const {
    return json::parse(graspsim::testing::readText(fs::path(out) / "result.json"));
  }
};

TEST_F(PluginCliTest, AGeneratorThatWrapsTheBuiltinOneReRanksItsCandidates) {
  const std::string inverted = scenario("inverted", "grasp_generator", "test_inverted");
  const std::string out = (dir_ / "inverted").string(), plain = (dir_ / "plain").string();
  const CliRun r = runCli("run " + inverted + " --seed 2 --plugin " + kPlugin + " --out " + out);
  ASSERT_TRUE(r.exitCode() == 0 || r.exitCode() == 1) << r.output;
  const CliRun b = runCli("run scenarios/pick_cylinder.yaml --seed 2 --out " + plain);
  ASSERT_EQ(b.exitCode(), 0) << b.output;
  // The same candidates, each score turned over: the planner was handed the inverted ones.
  const json mine = result(out)["perception"]["grasp_scores"], builtin = result(plain)["perception"]["grasp_scores"];
  EXPECT_EQ(mine["count"], builtin["count"]);
  EXPECT_NEAR(mine["max"].get<double>(), 1.0 - builtin["min"].get<double>(), 1e-6);
  EXPECT_NEAR(mine["min"].get<double>(), 1.0 - builtin["max"].get<double>(), 1e-6);
}

TEST_F(PluginCliTest, AGeneratorThatProposesNothingIsNoGraspWithItsNotes) {
  const CliRun r = runCli("run " + scenario("nothing", "grasp_generator", "test_nothing") + " --seed 1 --plugin " +
                          kPlugin + " --out " + (dir_ / "out").string());
  EXPECT_EQ(r.exitCode(), 1) << r.output;
  const json j = result((dir_ / "out").string());
  EXPECT_EQ(j["outcome"], "no_grasp");
  EXPECT_EQ(j["failure"]["layer"], "grasp");
  EXPECT_NE(j["message"].get<std::string>().find("the test plugin proposes nothing"), std::string::npos) << j["message"];
}

TEST_F(PluginCliTest, AGeneratorThatThrowsFailsTheEpisodeWithATypedCauseThatKeepsItsMessage) {
  const CliRun r = runCli("run " + scenario("throws", "grasp_generator", "test_throws") + " --seed 1 --plugin " +
                          kPlugin + " --out " + (dir_ / "out").string());
  EXPECT_EQ(r.exitCode(), 1) << r.output;
  const json j = result((dir_ / "out").string());
  EXPECT_EQ(j["outcome"], "plugin_error");
  EXPECT_EQ(j["failure"]["layer"], "grasp");
  EXPECT_EQ(j["failure"]["reason"], "plugin_error");
  const std::string want = "the grasp generator 'test_throws' (of " + fs::canonical(kPlugin).string() +
                           ") threw: the model file grasps.onnx is missing";
  EXPECT_NE(j["message"].get<std::string>().find(want), std::string::npos) << j["message"];
}

TEST_F(PluginCliTest, ADetectorThatWrapsTheBuiltinOneIsTheLooksDetector) {
  const CliRun r = runCli("run " + scenario("confident", "detector", "test_confident") + " --seed 1 --plugin " +
                          kPlugin + " --out " + (dir_ / "out").string());
  EXPECT_EQ(r.exitCode(), 0) << r.output;
  const json notes = result((dir_ / "out").string())["perception"]["notes"];
  EXPECT_NE(notes.dump().find("test_confident kept 1"), std::string::npos) << notes;
  const CliRun p = runCli("perceive " + scenario("confident", "detector", "test_confident") + " --plugin " + kPlugin +
                          " --out " + (dir_ / "perceive").string());
  EXPECT_EQ(p.exitCode(), 0) << p.output;
  EXPECT_NE(graspsim::testing::readText(dir_ / "perceive" / "perception.json").find("test_confident kept"),
            std::string::npos);
}

TEST_F(PluginCliTest, ACrashInAPluginEndsRunByItsSignalAfterALineNamingThePlugin) {
  const CliRun r = runCli("run " + scenario("crashes", "grasp_generator", "test_crashes") + " --seed 1 --plugin " +
                          kPlugin + " --out " + (dir_ / "out").string());
  // The shell reports a death by signal N as exit code 128 + N.
  EXPECT_EQ(r.exitCode(), 128 + SIGSEGV) << r.output;
  EXPECT_NE(r.output.find("graspsim: crashed in plugin " + fs::canonical(kPlugin).string() +
                          " (grasp generator 'test_crashes')"),
            std::string::npos)
      << r.output;
}

TEST_F(PluginCliTest, FilesThatAreNotPluginsAndNamesNobodyRegisteredAreExitTwoNamingTheFile) {
  const std::string text = write("notes.so", "not a library\n");
  const std::string plain = "run scenarios/pick_cylinder.yaml --seed 1 --out " + (dir_ / "o").string() + " --plugin ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {text, text + ": error: cannot load it as a shared library"},
      {(dir_ / "missing.so").string(), (dir_ / "missing.so").string() + ": error: no such plugin file"},
      {badPlugin(1), "it was built against graspsim 0.99.0 and this is graspsim 0."},
      {badPlugin(2), "not a graspsim plugin: it has no graspsim_plugin_version"},
      {badPlugin(3), "registering failed: no licence server"},
      {badPlugin(4), "the grasp generator 'builtin' is registered twice: by graspsim and by " +
                         fs::canonical(badPlugin(4)).string()},
  };
  for (const auto& [file, want] : cases) {
    SCOPED_TRACE(file);
    const CliRun r = runCli(plain + file);
    EXPECT_EQ(r.exitCode(), 2) << r.output;
    EXPECT_NE(r.output.find(want), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "o" / "result.json")) << "nothing ran";
  }
  // A scenario naming a generator that no loaded plugin registered: at its line.
  const std::string unknown = scenario("unknown", "grasp_generator", "test_inverted");
  const CliRun r = runCli("run " + unknown + " --seed 1");
  EXPECT_EQ(r.exitCode(), 2) << r.output;
  EXPECT_NE(r.output.find(unknown + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("error: 'perception.grasp_generator': no grasp generator is registered as 'test_inverted' "
                          "(registered: builtin)"),
            std::string::npos)
      << r.output;
}

TEST_F(PluginCliTest, BatchChecksPluginsInAChildRunsThemInEveryWorkerAndNamesThemInItsProvenance) {
  // A plugin that crashes while registering: a clear error before any worker starts.
  const CliRun crash = runCli("batch scenarios/pick_cylinder.yaml --seeds 1 --out " + (dir_ / "c").string() +
                              " --plugin " + badPlugin(5));
  EXPECT_EQ(crash.exitCode(), 2) << crash.output;
  EXPECT_NE(crash.output.find("a plugin crashed while registering"), std::string::npos) << crash.output;
  EXPECT_FALSE(fs::exists(dir_ / "c" / "episodes.jsonl"));

  const std::string plugin = (dir_ / "libmine.so").string();
  fs::copy_file(kPlugin, plugin);
  const std::string inverted = scenario("inverted", "grasp_generator", "test_inverted");
  const std::string args = "batch " + inverted + " --seeds 1-3 --quiet --plugin " + plugin + " --out ";
  const CliRun one = runCli(args + (dir_ / "w1").string() + " --workers 1");
  const CliRun two = runCli(args + (dir_ / "w2").string() + " --workers 2");
  ASSERT_EQ(one.exitCode(), 0) << one.output;
  ASSERT_EQ(two.exitCode(), 0) << two.output;
  const std::map<std::string, json> a = records(dir_ / "w1"), b = records(dir_ / "w2");
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a, b) << "fresh instances per episode: the same records at 1 and 2 workers";
  const json summary = json::parse(graspsim::testing::readText(dir_ / "w1" / "summary.json"));
  const json plugins = summary["provenance"]["plugins"];
  ASSERT_EQ(plugins.size(), 1u) << summary["provenance"];
  EXPECT_EQ(plugins[0]["file"], fs::canonical(plugin).string());
  EXPECT_EQ(plugins[0]["sha256"].get<std::string>().size(), 64u);
  EXPECT_NE(plugins[0]["names"].dump().find("grasp generator 'test_inverted'"), std::string::npos);

  // A changed plugin file is a changed input: resume refuses it.
  std::ofstream(plugin, std::ios::app) << "changed";
  const CliRun resumed = runCli(args + (dir_ / "w1").string() + " --resume");
  EXPECT_EQ(resumed.exitCode(), 2) << resumed.output;
  EXPECT_NE(resumed.output.find("a --plugin file) changed since"), std::string::npos) << resumed.output;
}

TEST_F(PluginCliTest, APluginThatCrashesOrHangsInABatchIsThatEpisodesRecordAndTheBatchGoesOn) {
  const std::string crashes = scenario("crashes", "grasp_generator", "test_crashes");
  const std::string hangs = scenario("hangs", "grasp_generator", "test_hangs");
  const std::string fine = scenario("fine", "grasp_generator", "test_inverted");
  const CliRun r = runCli("batch " + crashes + " " + hangs + " " + fine + " --seeds 1 --workers 2 --timeout-s 10 --quiet "
                          "--plugin " + kPlugin + " --out " + (dir_ / "b").string());
  EXPECT_EQ(r.exitCode(), 0) << r.output;
  const std::map<std::string, json> got = records(dir_ / "b");
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got.at("crashes#1")["outcome"], "crashed");
  EXPECT_NE(got.at("crashes#1").dump().find("crashed in plugin"), std::string::npos) << got.at("crashes#1");
  EXPECT_EQ(got.at("hangs#1")["outcome"], "hung");
  // The worker, told it is hung, named the plugin whose code it was running.
  const std::string in_plugin = "in plugin " + fs::canonical(kPlugin).string() + " (grasp generator 'test_hangs')";
  EXPECT_NE(got.at("hangs#1")["failure"]["message"].get<std::string>().find(in_plugin), std::string::npos)
      << got.at("hangs#1")["failure"];
  // The episode ran (its attempts are its own) with the plugin's generator, in a worker of the
  // batch whose other episodes crashed and hung.
  for (const char* process_outcome : {"crashed", "hung", "error"}) {
    EXPECT_NE(got.at("fine#1")["outcome"], process_outcome);
  }
  EXPECT_FALSE(got.at("fine#1")["attempts"].empty()) << got.at("fine#1");
}

// A grasp generator that is a process: examples/grasp_server.py, in plain Python, proposes the
// episode's candidates; processes that misbehave are plugin_error naming the process, and nothing
// hangs.
TEST_F(PluginCliTest, AGraspProcessProposesTheCandidatesAndOneThatMisbehavesIsNamed) {
  const std::string server = std::string(GRASPSIM_SOURCE_DIR) + "/examples/grasp_server.py";
  const std::string good =
      scenario("process", "grasp_generator", "{process: [python3, " + server + "], timeout_s: 5}");
  const CliRun r = runCli("run " + good + " --seed 1 --out " + (dir_ / "good").string());
  EXPECT_EQ(r.exitCode(), 0) << r.output;
  const json j = result((dir_ / "good").string());
  EXPECT_EQ(j["outcome"], "success");
  EXPECT_EQ(j["perception"]["grasp_scores"]["count"], 16) << "the server's 16 side grasps";

  const std::string bad = std::string(GRASPSIM_SOURCE_DIR) + "/tests/processes/bad_grasp_server.py";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"garbage", "the grasp process 'python3 bad_grasp_server.py garbage': answered what is not a JSON line: "
                  "'this is not json'"},
      {"die", "ended before it answered: it exited with status 3"},
      {"hang", "did not answer within 1 s (timeout_s); it was killed"},
      {"wrong_type", "'candidates[0].score' must be a finite number, got the string \"high\""},
      {"error", "answered an error: the model is still loading"},
      {"wrong_id", "its answer to request 1: error: 'id' must be 1 (the request's), got the number 2"},
  };
  for (const auto& [mode, want] : cases) {
    SCOPED_TRACE(mode);
    const std::string file =
        scenario(mode, "grasp_generator", "{process: [python3, " + bad + ", " + mode + "], timeout_s: 1}");
    const std::string out = (dir_ / mode).string();
    const CliRun run = runCli("run " + file + " --seed 1 --out " + out);
    EXPECT_EQ(run.exitCode(), 1) << run.output;
    const json k = result(out);
    EXPECT_EQ(k["outcome"], "plugin_error");
    EXPECT_EQ(k["failure"]["layer"], "grasp");
    EXPECT_NE(k["message"].get<std::string>().find(want), std::string::npos) << k["message"];
  }
  const std::string missing = scenario("missing", "grasp_generator", "{process: [no_such_program_here]}");
  const CliRun m = runCli("run " + missing + " --seed 1 --out " + (dir_ / "missing").string());
  EXPECT_EQ(m.exitCode(), 1) << m.output;
  EXPECT_NE(result((dir_ / "missing").string())["message"].get<std::string>().find(
                "cannot start 'no_such_program_here': No such file or directory"),
            std::string::npos);
}

}  // namespace
