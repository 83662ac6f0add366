// graspsim batch as a user runs it: real episodes in child processes, an injected crash and
// hang, the same records with 1 and 2 workers, a batch killed with SIGKILL and resumed, and
// bad input.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct CliRun {
  int exit_code = -1;
  std::string output;
};

CliRun shell(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  CliRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  char buf[4096];
  while (pipe != nullptr && fgets(buf, sizeof buf, pipe) != nullptr) r.output += buf;
  const int status = pipe != nullptr ? pclose(pipe) : -1;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

CliRun runCli(const std::string& args, const std::string& env = "") {
  return shell(env + " " + std::string(GRASPSIM_BINARY) + " " + args);
}

// Records by (scenario, seed), less what depends on the wall clock.
std::map<std::string, json> records(const fs::path& dir) {
  std::map<std::string, json> out;
  std::ifstream in(dir / "episodes.jsonl");
  std::string line;
  while (std::getline(in, line)) {
    json r = json::parse(line);
    r.erase("wall_time_s");
    if (r["failure"].is_object()) r["failure"].erase("stderr_tail");
    out[r["scenario"].get<std::string>() + "#" + std::to_string(r["seed"].get<int>())] = r;
  }
  return out;
}

class BatchCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("graspsim_batch_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

constexpr const char* kTwoScenarios = "batch scenarios/pick_cylinder.yaml scenarios/clutter.yaml --seeds 1-5 --quiet";
// Seed 2 of pick_cylinder crashes (SIGSEGV) and seed 3 hangs: only the child reads this.
constexpr const char* kFaults = "GRASPSIM_FAULT=crash:pick_cylinder:2,hang:pick_cylinder:3";

TEST_F(BatchCliTest, CrashAndHangAreOutcomesAndRecordsDoNotDependOnTheWorkers) {
  const std::string junit = (dir_ / "junit.xml").string();
  const CliRun two = runCli(
      std::string(kTwoScenarios) + " --workers 2 --timeout-s 8 --junit " + junit + " --out " + (dir_ / "w2").string(),
      kFaults);
  ASSERT_EQ(two.exit_code, 0) << two.output;
  const auto r2 = records(dir_ / "w2");
  ASSERT_EQ(r2.size(), 10u);
  const json& crashed = r2.at("pick_cylinder#2");
  EXPECT_EQ(crashed["outcome"], "crashed");
  EXPECT_EQ(crashed["failure"]["signal"], SIGSEGV);
  EXPECT_EQ(crashed["failure"]["layer"], "process");
  const json& hung = r2.at("pick_cylinder#3");
  EXPECT_EQ(hung["outcome"], "hung");
  EXPECT_EQ(hung["failure"]["reason"], "timeout");
  for (const char* k : {"pick_cylinder#1", "pick_cylinder#4", "clutter#1", "clutter#5"}) {
    EXPECT_EQ(r2.at(k)["outcome"], "success") << k << ": " << r2.at(k).dump();
    EXPECT_TRUE(fs::exists(dir_ / "w2" / r2.at(k)["dir"].get<std::string>() / "result.json")) << k;
    EXPECT_FALSE(fs::exists(dir_ / "w2" / r2.at(k)["dir"].get<std::string>() / "rgb.png")) << k;  // --keep failures
  }
  EXPECT_EQ(r2.at("pick_cylinder#1")["sha256"].get<std::string>().size(), 64u);

  // summary.json: sorted by scenario, rates with their Wilson intervals.
  std::ifstream in(dir_ / "w2" / "summary.json");
  const json summary = json::parse(in);
  ASSERT_EQ(summary["scenarios"].size(), 2u);
  EXPECT_EQ(summary["scenarios"][0]["scenario"], "clutter");
  const json& pick = summary["scenarios"][1];
  EXPECT_EQ(pick["n"], 5);
  EXPECT_EQ(pick["outcomes"]["crashed"], 1);
  EXPECT_EQ(pick["outcomes"]["hung"], 1);
  EXPECT_EQ(pick["failure_layers"]["process"], 2);
  EXPECT_LT(pick["wilson95"][0].get<double>(), pick["rate"].get<double>());
  EXPECT_GT(pick["wilson95"][1].get<double>(), pick["rate"].get<double>());
  EXPECT_EQ(summary["total"]["n"], 10);

  // JUnit, as a CI server's parser reads it: a suite per scenario, a case per seed, a failure
  // element with the outcome and the cause.
  const CliRun parsed = shell("/usr/bin/python3 tests/tools/junit_check.py " + junit);
  ASSERT_EQ(parsed.exit_code, 0) << parsed.output;
  const json j = json::parse(parsed.output);
  EXPECT_EQ(j["tests"], 10);
  ASSERT_EQ(j["suites"].size(), 2u);
  const json& pick_suite = j["suites"][1];
  EXPECT_EQ(pick_suite["name"], "pick_cylinder");
  EXPECT_EQ(pick_suite["tests"], 5);
  EXPECT_GE(pick_suite["failures"].get<int>(), 2);
  EXPECT_EQ(pick_suite["cases"][0]["name"], "pick_cylinder[seed=1]");
  const json& crash_case = pick_suite["cases"][1];
  EXPECT_EQ(crash_case["name"], "pick_cylinder[seed=2]");
  ASSERT_TRUE(crash_case["failure"].is_array());
  EXPECT_EQ(crash_case["failure"][0], "crashed");
  EXPECT_NE(crash_case["failure"][1].get<std::string>().find("killed by signal 11"), std::string::npos);
  EXPECT_NE(crash_case["failure"][2].get<std::string>().find("layer: process"), std::string::npos);
  EXPECT_EQ(pick_suite["cases"][2]["failure"][0], "hung");
  EXPECT_GT(pick_suite["cases"][0]["time"].get<double>(), 0.0);

  const CliRun one =
      runCli(std::string(kTwoScenarios) + " --workers 1 --timeout-s 8 --out " + (dir_ / "w1").string(), kFaults);
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_EQ(records(dir_ / "w1"), r2);
}

TEST_F(BatchCliTest, BatchKilledWithSigkillAndResumedGivesTheSameRecords) {
  const fs::path full = dir_ / "full", cut = dir_ / "cut";
  ASSERT_EQ(runCli(std::string(kTwoScenarios) + " --workers 2 --out " + full.string()).exit_code, 0);
  // Start the same batch, kill it hard once some records are written.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(GRASPSIM_BINARY, GRASPSIM_BINARY, "batch", "scenarios/pick_cylinder.yaml", "scenarios/clutter.yaml",
          "--seeds", "1-5", "--quiet", "--workers", "2", "--out", cut.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (records(cut).size() < 3 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  const std::size_t before = records(cut).size();
  ASSERT_GE(before, 3u);
  ASSERT_LT(before, 10u) << "the batch finished before it was killed";
  // Without --resume the directory is refused; with it, only what is missing runs.
  const CliRun refused = runCli(std::string(kTwoScenarios) + " --out " + cut.string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.output.find("holds another batch's results; pass --resume"), std::string::npos) << refused.output;
  const CliRun resumed =
      runCli("batch scenarios/pick_cylinder.yaml scenarios/clutter.yaml --seeds 1-5 --workers 2 --resume --out " +
             cut.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resuming, " + std::to_string(before) + " of 10 done before"), std::string::npos)
      << resumed.output;
  EXPECT_EQ(records(cut), records(full));
}

// Ctrl-C: no more seeds are handed out, the running episodes finish and are recorded, the
// summary covers exactly what finished, and the exit code is 130.
TEST_F(BatchCliTest, InterruptFinishesTheRunningEpisodesAndSummarisesThem) {
  const fs::path out = dir_ / "b";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(GRASPSIM_BINARY, GRASPSIM_BINARY, "batch", "scenarios/pick_cylinder.yaml", "--seeds", "1-40", "--quiet",
          "--workers", "2", "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (records(out).size() < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::size_t done = records(out).size();
  EXPECT_GE(done, 2u);
  EXPECT_LT(done, 40u);
  std::ifstream in(out / "summary.json");
  const json summary = json::parse(in);
  EXPECT_EQ(summary["total"]["n"].get<std::size_t>(), done);
}

TEST_F(BatchCliTest, ResumeRefusesAChangedScenario) {
  std::string text;
  {
    std::ifstream in("scenarios/pick_cylinder.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  const std::string model = "../models/ur5e_gripper.xml";
  text.replace(text.find(model), model.size(), fs::absolute("models/ur5e_gripper.xml").string());
  const fs::path scenario = dir_ / "pick.yaml";
  std::ofstream(scenario) << text;
  const std::string args = "batch " + scenario.string() + " --seeds 1 --quiet --out " + (dir_ / "b").string();
  ASSERT_EQ(runCli(args).exit_code, 0);
  std::ofstream(scenario, std::ios::app) << "# edited\n";
  const CliRun r = runCli(args + " --resume");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("pick.yaml: error: the scenario changed since"), std::string::npos) << r.output;
}

TEST_F(BatchCliTest, BadInputIsReportedAllTogetherBeforeAnythingRuns) {
  const CliRun r =
      runCli("batch scenarios/pick_cylinder.yaml nowhere.yaml --seeds 5-2 --workers 0 --timeout-s -1 --out " +
             (dir_ / "b").string());
  EXPECT_EQ(r.exit_code, 2);
  for (const char* what : {"--workers: error: must be at least 1", "--timeout-s: error: must be > 0",
                           "--seeds: error: '5-2' runs backwards", "nowhere.yaml: error: no such file"}) {
    EXPECT_NE(r.output.find(what), std::string::npos) << what << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(dir_ / "b" / "episodes.jsonl"));
  const CliRun unwritable = runCli("batch scenarios/pick_cylinder.yaml --seeds 1 --out /proc/graspsim_batch");
  EXPECT_EQ(unwritable.exit_code, 2) << unwritable.output;
  EXPECT_NE(unwritable.output.find("/proc/graspsim_batch"), std::string::npos) << unwritable.output;
}

}  // namespace
