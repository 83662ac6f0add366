// graspsim batch as a user runs it: real episodes in child processes, an injected crash and
// hang, the same records with 1 and 2 workers, a batch killed with SIGKILL and resumed, a disk
// that fills up, the HTML report of real failures, and bad input.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fcntl.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "support/files.h"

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

// Records by (scenario, seed), less what depends on the wall clock (times and compute times).
std::map<std::string, json> records(const fs::path& dir) {
  std::map<std::string, json> out;
  std::ifstream in(dir / "episodes.jsonl");
  std::string line;
  while (std::getline(in, line)) {
    json r = json::parse(line);
    r.erase("wall_time_s");
    r.erase("timings_ms");
    r.erase("stage_ms");
    if (r["failure"].is_object()) r["failure"].erase("stderr_tail");
    out[r["scenario"].get<std::string>() + "#" + std::to_string(r["seed"].get<int>())] = r;
  }
  return out;
}

class BatchCliTest : public graspsim::testing::TempDirTest {};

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
  // at() and value(), not a const json's operator[], which is undefined for a missing key.
  EXPECT_EQ(crashed.at("outcome"), "crashed") << crashed.dump();
  EXPECT_EQ(crashed.at("failure").value("signal", 0), SIGSEGV);
  EXPECT_EQ(crashed.at("failure").value("layer", ""), "process");
  const json& hung = r2.at("pick_cylinder#3");
  EXPECT_EQ(hung.at("outcome"), "hung");
  EXPECT_EQ(hung.at("failure").value("reason", ""), "timeout");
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
  const CliRun parsed = shell("/usr/bin/python3 tests/cli/junit_check.py " + junit);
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

  // tools/same-records, the refactors' check, agrees; and names a record that differs.
  const std::string same = "tools/same-records " + (dir_ / "w2").string() + " " + (dir_ / "w1").string();
  const CliRun agreed = shell(same);
  EXPECT_EQ(agreed.exit_code, 0) << agreed.output;
  EXPECT_NE(agreed.output.find("10 records, identical less wall-clock times"), std::string::npos) << agreed.output;
  std::string log = graspsim::testing::readText(dir_ / "w1" / "episodes.jsonl");
  const std::size_t at = log.find("\"sim_time_s\":");
  ASSERT_NE(at, std::string::npos);
  log.insert(at + 13, "1");  // one record's sim time changed
  std::ofstream(dir_ / "w1" / "episodes.jsonl") << log;
  const CliRun differed = shell(same);
  EXPECT_EQ(differed.exit_code, 1) << differed.output;
  EXPECT_NE(differed.output.find("sim_time_s differ"), std::string::npos) << differed.output;
  EXPECT_NE(differed.output.find("1 of 10 records differ"), std::string::npos) << differed.output;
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

// Ctrl-C, or SIGTERM (a cluster's time limit): no more seeds are handed out, the running
// episodes finish and are recorded, the summary covers exactly what finished, and the exit code
// is 128 + the signal.
void interruptAndCheck(const fs::path& out, int sig) {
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
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
  const std::size_t done = records(out).size();
  EXPECT_GE(done, 2u);
  EXPECT_LT(done, 40u);
  std::ifstream in(out / "summary.json");
  const json summary = json::parse(in);
  EXPECT_EQ(summary["total"]["n"].get<std::size_t>(), done);
}

TEST_F(BatchCliTest, InterruptFinishesTheRunningEpisodesAndSummarisesThem) { interruptAndCheck(dir_ / "b", SIGINT); }

TEST_F(BatchCliTest, SigtermIsAnInterruptToo) { interruptAndCheck(dir_ / "b", SIGTERM); }

void replace(std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

// pick_cylinder.yaml written into `dir` as `name`.yaml (the model path made absolute), with
// `edit` applied to its text.
fs::path scenarioCopy(const fs::path& dir, const std::string& name, const std::function<void(std::string&)>& edit) {
  std::string text = graspsim::testing::readText("scenarios/pick_cylinder.yaml");
  replace(text, "../models/ur5e_gripper.xml", fs::absolute("models/ur5e_gripper.xml").string());
  replace(text, "name: pick_cylinder", "name: " + name);
  edit(text);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  return file;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A can too heavy for its friction (2 mu F = 6.4 N at most against m g >= 7.8 N) fails every
// seed; each failure keeps its images, overlay and thumbnail and gets a row in the report with
// the thumbnail inline and a link to its directory; under --record failures it keeps its
// recording, keyframe sheet (inline too) and video; the successes of the other scenario keep
// result.json only.
TEST_F(BatchCliTest, FailuresKeepTheirImagesAndRecordingsAndAppearInTheReport) {
  const fs::path slippery = scenarioCopy(dir_, "slippery_can", [](std::string& text) {
    replace(text, "mass: {uniform: [0.2, 0.4]}", "mass: {uniform: [0.8, 1.0]}");
    replace(text, "friction: {uniform: [0.8, 1.2]}", "friction: {uniform: [0.03, 0.08]}");
  });
  const fs::path out = dir_ / "b", html = dir_ / "reports" / "report.html";
  fs::create_directories(html.parent_path());
  const CliRun r = runCli("batch " + slippery.string() + " scenarios/pick_cylinder.yaml --seeds 1-3 --workers 2 " +
                          "--quiet --record failures --out " + out.string() + " --html " + html.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto recs = records(out);
  ASSERT_EQ(recs.size(), 6u);
  int failures = 0;
  for (const auto& [key, rec] : recs) {
    const fs::path episode = out / rec["dir"].get<std::string>();
    const bool failed = !rec["success"].get<bool>();
    failures += failed ? 1 : 0;
    for (const char* file : {"rgb.png", "depth.png", "cloud.ply", "overlay.png", "thumb.jpg", "recording",
                             "keyframes.jpg", "video.mp4"}) {
      EXPECT_EQ(fs::exists(episode / file), failed) << key << ": " << file;
    }
    EXPECT_EQ(rec["success"].get<bool>(), key.rfind("pick_cylinder#", 0) == 0) << key << ": " << rec.dump();
  }
  ASSERT_EQ(failures, 3);
  EXPECT_FALSE(fs::exists(out / "report.html"));  // --html put it elsewhere
  const std::string report = graspsim::testing::readText(html);
  EXPECT_EQ(report.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(report.find("<h2>Failures (3)</h2>"), std::string::npos);
  EXPECT_EQ(count(report, "data:image/jpeg;base64,/9j/"), 6u);  // a JPEG's first bytes, base64
  EXPECT_EQ(count(report, "<img class=\"keys\""), 3u);           // each failure's keyframe sheet
  for (int seed = 1; seed <= 3; ++seed) {  // bounded on the page, the full sheet a click away
    EXPECT_NE(report.find("href=\"../b/slippery_can/" + std::to_string(seed) + "/keyframes.jpg\" title=\"the full "
                          "keyframe sheet\"><img class=\"keys\""),
              std::string::npos)
        << seed;
  }
  EXPECT_NE(report.find("img.keys { max-width: 480px; max-height: 270px;"), std::string::npos);
  EXPECT_EQ(count(report, "/video.mp4\">video</a>"), 3u);
  for (int seed = 1; seed <= 3; ++seed) {  // links relative to the report's folder
    EXPECT_NE(report.find("href=\"../b/slippery_can/" + std::to_string(seed) + "/\""), std::string::npos) << seed;
  }
  EXPECT_EQ(report.find("href=\"../b/pick_cylinder/"), std::string::npos);
  EXPECT_EQ(count(report, "<svg"), 2u * 3u + 1u);  // interval, outcome and layer bars; histogram
  EXPECT_EQ(report.find("http"), std::string::npos);  // self-contained: nothing to fetch
  std::ifstream in(out / "summary.json");
  const json summary = json::parse(in);
  const json& slip = summary["scenarios"][1];
  EXPECT_EQ(slip["scenario"], "slippery_can");
  EXPECT_EQ(slip["seeds"], "1-3");
  EXPECT_EQ(slip["successes"], 0);
  EXPECT_GT(slip["compute_ms_p50"]["perceive"].get<double>(), 0.0);
  ASSERT_FALSE(slip["stage_compute_ms_p50"].empty());
  EXPECT_EQ(slip["stage_compute_ms_p50"][0]["stage"], "pick/current state");  // the tree's order
}

// A disk that fills up while the batch writes (a file-size limit makes the write fail as a full
// disk does): the batch stops handing out seeds and exits 2 naming the file, episodes.jsonl
// stays whole lines of JSON, and a resume with room completes it.
TEST_F(BatchCliTest, AFullDiskKeepsTheRecordsWrittenSoFar) {
  const fs::path out = dir_ / "b";
  const fs::path log = dir_ / "stderr.txt";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    // Room for a result.json (about 7 kB), not for the 12 records (about 1.1 kB each).
    const rlimit limit{10000, 10000};
    setrlimit(RLIMIT_FSIZE, &limit);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDERR_FILENO);
    execl(GRASPSIM_BINARY, GRASPSIM_BINARY, "batch", "scenarios/pick_cylinder.yaml", "--seeds", "1-12", "--quiet",
          "--keep", "none", "--workers", "2", "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(graspsim::testing::readText(log).find("episodes.jsonl: error: cannot append a record"), std::string::npos)
      << graspsim::testing::readText(log);
  const std::string text = graspsim::testing::readText(out / "episodes.jsonl");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const std::size_t written = records(out).size();  // throws on a line that is not JSON
  EXPECT_GE(written, 3u);
  EXPECT_LT(written, 12u);
  for (const auto& [key, rec] : records(out)) {  // an episode whose own result did not fit is an error
    EXPECT_TRUE(rec["outcome"] == "success" || rec["outcome"] == "error") << key << ": " << rec.dump();
  }
  const CliRun resumed =
      runCli("batch scenarios/pick_cylinder.yaml --seeds 1-12 --quiet --workers 2 --resume --out " + out.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(records(out).size(), 12u);
}

// Records less their directory, which a merge rewrites relative to its own.
std::map<std::string, json> recordsLessDir(const fs::path& dir) {
  std::map<std::string, json> out = records(dir);
  for (auto& [key, r] : out) r.erase("dir");
  return out;
}

// --shard splits a suite into disjoint parts whose merge is the batch run whole; a merge refuses
// overlapping or incomplete shards; compare passes the same results and catches a real
// regression (a grip too weak to lift the can), naming the seeds and how to re-run them.
TEST_F(BatchCliTest, ShardsMergeIntoTheWholeBatchAndCompareCatchesARegression) {
  const fs::path suite = dir_ / "suite.yaml";
  std::ofstream(suite) << "- {scenario: " << fs::absolute("scenarios/pick_cylinder.yaml").string() << ", seeds: 1-3}\n"
                       << "- {scenario: " << fs::absolute("scenarios/clutter.yaml").string() << ", seeds: 1-3}\n";
  const fs::path whole = dir_ / "whole", baseline = dir_ / "baseline.json";
  ASSERT_EQ(runCli("batch " + suite.string() + " --quiet --workers 2 --out " + whole.string() + " --write-baseline " +
                   baseline.string())
                .exit_code,
            0);
  std::vector<std::string> shards;
  for (int i = 0; i < 2; ++i) {
    shards.push_back((dir_ / ("shard" + std::to_string(i))).string());
    const CliRun r = runCli("batch " + suite.string() + " --quiet --workers 1 --shard " + std::to_string(i) +
                            "/2 --out " + shards.back());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(records(shards.back()).size(), 3u);  // 6 episodes, balanced
  }
  const CliRun merged = runCli("merge " + shards[0] + " " + shards[1] + " --quiet --out " + (dir_ / "merged").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_EQ(recordsLessDir(dir_ / "merged"), recordsLessDir(whole));
  for (const auto& [key, r] : records(dir_ / "merged")) {  // directories point into the shards
    EXPECT_TRUE(fs::exists(dir_ / "merged" / r["dir"].get<std::string>() / "result.json")) << key;
  }
  EXPECT_TRUE(fs::exists(dir_ / "merged" / "report.html"));

  const CliRun missing = runCli("merge " + shards[0] + " --quiet --out " + (dir_ / "m1").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("3 episodes of the suite are in no directory"), std::string::npos) << missing.output;
  EXPECT_EQ(runCli("merge " + shards[0] + " --quiet --allow-missing --out " + (dir_ / "m2").string()).exit_code, 0);
  const CliRun overlap = runCli("merge " + shards[0] + " " + whole.string() + " --quiet --out " + (dir_ / "m3").string());
  EXPECT_EQ(overlap.exit_code, 2);
  EXPECT_NE(overlap.output.find("shards must not overlap"), std::string::npos) << overlap.output;

  const CliRun same = runCli("compare " + baseline.string() + " " + (dir_ / "merged").string());
  EXPECT_EQ(same.exit_code, 0) << same.output;
  EXPECT_NE(same.output.find("verdict: pass"), std::string::npos) << same.output;
  std::ifstream in(dir_ / "merged" / "compare.json");
  const json c = json::parse(in);
  EXPECT_EQ(c["scenarios"][1]["paired"]["both_succeed"], 3);

  // The same can, gripped with 1 N per finger: it cannot be lifted.
  const fs::path weak = scenarioCopy(dir_, "pick_cylinder", [](std::string& text) {
    replace(text, "grip_force: 40 ", "grip_force: 1 ");
  });
  const fs::path weak_dir = dir_ / "weak", junit = dir_ / "compare.xml";
  ASSERT_EQ(runCli("batch " + weak.string() + " --seeds 1-3 --quiet --workers 2 --keep none --out " + weak_dir.string())
                .exit_code,
            0);
  const CliRun worse = runCli("compare " + baseline.string() + " " + weak_dir.string() + " --max-drop 0.1 --junit " +
                              junit.string());
  EXPECT_EQ(worse.exit_code, 1) << worse.output;
  EXPECT_NE(worse.output.find("verdict: regression"), std::string::npos) << worse.output;
  EXPECT_NE(worse.output.find("graspsim run " + weak.string() + " --seed 1 --explain"), std::string::npos)
      << worse.output;
  EXPECT_NE(worse.output.find("the scenario file differs from the baseline's"), std::string::npos) << worse.output;
  EXPECT_NE(worse.output.find("scenario clutter is only in the baseline"), std::string::npos) << worse.output;
  const CliRun parsed = shell("/usr/bin/python3 tests/cli/junit_check.py " + junit.string());
  ASSERT_EQ(parsed.exit_code, 0) << parsed.output;
  EXPECT_EQ(json::parse(parsed.output)["suites"][0]["failures"], 1);

  const CliRun bad = runCli("compare " + baseline.string() + " " + (dir_ / "nothing").string() + " --alpha 2");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("--alpha: error"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("nothing: error: no such file or directory"), std::string::npos) << bad.output;
}

// The project's own quick gate (suites/quick.yaml): 10 seeds of each entry of the bundled suite,
// every outcome the same as the bundled baseline's on those seeds (--exact).
TEST_F(BatchCliTest, TheQuickGatePassesAgainstTheBundledBaseline) {
  const fs::path out = dir_ / "quick";
  const CliRun ran = runCli("batch suites/quick.yaml --workers 2 --quiet --keep none --out " + out.string());
  ASSERT_EQ(ran.exit_code, 0) << ran.output;
  std::size_t entries = 0;  // one "- {scenario: ...}" line each (tests/batch checks them)
  std::istringstream suite(graspsim::testing::readText("suites/quick.yaml"));
  for (std::string line; std::getline(suite, line);) entries += line.rfind("- {scenario: ", 0) == 0;
  ASSERT_GE(entries, 17u);
  EXPECT_EQ(records(out).size(), 10 * entries);
  const CliRun compared = runCli("compare suites/baselines/regression.json " + out.string() + " --exact");
  EXPECT_EQ(compared.exit_code, 0) << compared.output;
  std::ifstream in(out / "compare.json");
  const json c = json::parse(in);
  EXPECT_EQ(c["exact"], true);
  ASSERT_EQ(c["scenarios"].size(), entries);
  for (const json& s : c["scenarios"]) {
    EXPECT_EQ(s["seeds_compared"], 10) << s.dump();
    EXPECT_EQ(s["changed_seeds"].size(), 0u) << s.dump();
  }
}

// On a terminal the progress is one line redrawn in place with a bar; in a log, whole lines.
TEST_F(BatchCliTest, ProgressIsALiveBarOnATerminalAndLinesInALog) {
  const std::string args = std::string(GRASPSIM_BINARY) + " batch scenarios/pick_cylinder.yaml --seeds 1-2 --workers 2 --out ";
  // script(1) runs the batch on a pseudo-terminal.
  const CliRun tty = shell("script -qec '" + args + (dir_ / "tty").string() + "' /dev/null");
  ASSERT_EQ(tty.exit_code, 0) << tty.output;
  EXPECT_NE(tty.output.find("\r[###############...............] 1/2 done"), std::string::npos) << tty.output;
  EXPECT_NE(tty.output.find("\r[##############################] 2/2 done"), std::string::npos) << tty.output;
  const CliRun log = runCli(std::string("batch scenarios/pick_cylinder.yaml --seeds 1-2 --workers 2 --out ") +
                            (dir_ / "log").string());
  ASSERT_EQ(log.exit_code, 0) << log.output;
  EXPECT_EQ(log.output.find('\r'), std::string::npos) << log.output;
  EXPECT_NE(log.output.find("batch: 2/2 done, 2 successes (100.0%"), std::string::npos) << log.output;
}

TEST_F(BatchCliTest, ResumeRefusesAChangedScenarioOrWorldModel) {
  const fs::path scenario = scenarioCopy(dir_, "pick", [](std::string&) {});
  const std::string args = "batch " + scenario.string() + " --seeds 1 --quiet --out " + (dir_ / "b").string();
  ASSERT_EQ(runCli(args).exit_code, 0);
  const CliRun oracle = runCli(args + " --resume --oracle");  // the same seeds with another world model
  EXPECT_EQ(oracle.exit_code, 2);
  EXPECT_NE(oracle.output.find("resume with the same --oracle setting"), std::string::npos) << oracle.output;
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
