// The graspsim binary as a user runs it: exit codes, messages and the files it writes.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include <cstdio>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

#include "support/files.h"

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

CliRun runCli(const std::string& args) {
  const std::string cmd = std::string(GRASPSIM_BINARY) + " " + args + " 2>&1";
  CliRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class CliTest : public graspsim::testing::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    bundled_ = graspsim::testing::readText("scenarios/pick_cylinder.yaml");
    // In the temp dir the relative model path would not resolve: make it absolute.
    replace(bundled_, "../models/ur5e_gripper.xml", fs::absolute("models/ur5e_gripper.xml").string());
  }

  static void replace(std::string& text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  // Writes the bundled scenario with one edit; returns its path and the edited line (1-based).
  std::pair<std::string, int> edited(const std::string& from, const std::string& to) {
    std::string text = bundled_;
    replace(text, from, to);
    const size_t at = text.find(to);
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
    const fs::path p = dir_ / "bad.yaml";
    std::ofstream(p) << text;
    return {p.string(), line};
  }
  void expectBadInput(const std::string& from, const std::string& to, const std::string& key) {
    const auto [path, line] = edited(from, to);
    const CliRun r = runCli("run " + path + " --oracle --out " + (dir_ / "out").string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(path + ":" + std::to_string(line) + ":"), std::string::npos)
        << "expected " << path << ":" << line << ": in\n" << r.output;
    EXPECT_NE(r.output.find(key), std::string::npos) << "expected key " << key << " in\n" << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "result.json")) << "no result for bad input";
  }

  std::string bundled_;
};

TEST_F(CliTest, UnknownKeyNamesFileLineAndKey) {
  expectBadInput("    radius: {uniform", "    radus: {uniform", "radus");
}
TEST_F(CliTest, WrongTypeNamesFileLineAndKey) {
  expectBadInput("mass: {uniform: [0.2, 0.4]}", "mass: heavy", "objects[0].mass");
}
TEST_F(CliTest, MissingModelFileNamesFileLineAndKey) {
  expectBadInput(fs::absolute("models/ur5e_gripper.xml").string(), "/nonexistent/robot.xml", "robot.model");
}
TEST_F(CliTest, NegativeRadiusNamesFileLineAndKey) {
  expectBadInput("radius: {uniform: [0.025, 0.040]}", "radius: -0.03", "objects[0].radius");
}
TEST_F(CliTest, ObjectOffTheTableNamesFileLineAndKey) {
  expectBadInput("position: [{uniform: [0.40, 0.60]}", "position: [{uniform: [2.40, 2.60]}",
                 "objects[0].position");
}

// When nothing was planned, --explain gives the failure's layer, reason and stage instead.
TEST_F(CliTest, ExplainWithoutAPlanGivesTheCause) {
  // A can wider than the gripper's stroke: perception finds it and rejects every grasp.
  const std::string path = edited("radius: {uniform: [0.025, 0.040]}", "radius: 0.046").first;
  const CliRun r = runCli("run " + path + " --explain --out " + (dir_ / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("no task was planned: grasp failure (no_grasp_candidate) at 'perceive'"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("exceeds the gripper stroke 85.0 mm"), std::string::npos) << r.output;
  const nlohmann::json j = nlohmann::json::parse(graspsim::testing::readText(dir_ / "out" / "result.json"));
  EXPECT_EQ(j["outcome"], "no_grasp");
  EXPECT_EQ(j["failure"]["reason"], "no_grasp_candidate");
}

// A target the camera may not see is refused before the episode (exit 2, at the camera's line),
// not run into a perception miss; the oracle, told the truth, needs no camera and runs.
TEST_F(CliTest, ATargetOutOfViewIsRefusedBeforeTheEpisode) {
  const std::string path = edited("look_at: [0.45, 0.0, 0.0]", "look_at: [0.45, 3.0, 0.0]").first;
  const CliRun r = runCli("run " + path + " --out " + (dir_ / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(":33:5: error: the target 'can' may stand outside the view of camera 'front'"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "result.json"));
  EXPECT_EQ(runCli("run " + path + " --oracle --out " + (dir_ / "oracle").string()).exit_code, 0);
  EXPECT_EQ(runCli("perceive " + path + " --out " + (dir_ / "p").string()).exit_code, 2);
}

TEST_F(CliTest, RunWritesResultImagesAndCloud) {
  const fs::path out = dir_ / "out";
  const CliRun r = runCli("run scenarios/pick_cylinder.yaml --oracle --seed 4 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("success"), std::string::npos) << r.output;
  const nlohmann::json j = nlohmann::json::parse(graspsim::testing::readText(out / "result.json"));
  EXPECT_EQ(j["outcome"], "success");
  EXPECT_EQ(j["success"], true);
  EXPECT_EQ(j["seed"], 4);
  EXPECT_GT(j["wall_time_s"].get<double>(), 0.0);
  EXPECT_GT(j["timings_ms"]["perceive"].get<double>(), 0.0);  // the capture and the truth
  EXPECT_GE(j["timings_ms"]["total"].get<double>(), 1000 * j["wall_time_s"].get<double>() - 1e-9);
  const cv::Mat rgb = cv::imread((out / "rgb.png").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat depth = cv::imread((out / "depth.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(rgb.empty());
  ASSERT_FALSE(depth.empty());
  EXPECT_EQ(rgb.type(), CV_8UC3);
  EXPECT_EQ(depth.type(), CV_16UC1);
  EXPECT_EQ(depth.cols, 640);
  EXPECT_EQ(depth.rows, 480);
  // The image centre sees the table about 1 m away: millimetres, not metres.
  const uint16_t centre_mm = depth.at<uint16_t>(240, 320);
  EXPECT_GT(centre_mm, 500);
  EXPECT_LT(centre_mm, 1500);
  EXPECT_EQ(graspsim::testing::readText(out / "cloud.ply").rfind("ply\n", 0), 0u);
}

// lint: exit 0 with warnings only, 1 with errors, 2 for a file that is not a robot description.
TEST_F(CliTest, LintExitCodes) {
  const std::string model_dir = std::string(GRASPSIM_SOURCE_DIR) + "/models/ur5e_yframes/";
  const std::string lint_dir = std::string(GRASPSIM_SOURCE_DIR) + "/tests/fixtures/lint/";
  const std::string packages = " --package ur5e_yframes=" + model_dir;
  CliRun r = runCli("lint " + model_dir + "ur5e_yframes.urdf");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("URDF, 0 errors, 0 warnings"), std::string::npos) << r.output;
  r = runCli("lint " + lint_dir + "mimic.urdf" + packages);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("URDF, 0 errors, 1 warning"), std::string::npos) << r.output;
  r = runCli("lint " + lint_dir + "zero_effort.urdf" + packages);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("zero_effort.urdf:60: error: joint 'joint_4' has a zero or missing effort"), std::string::npos)
      << r.output;
  r = runCli("lint " + lint_dir + "missing_mesh.urdf --package ur5e_yframes=/nowhere");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("(looked for /nowhere/meshes/"), std::string::npos) << r.output;
  EXPECT_EQ(runCli("lint " + dir_.string()).exit_code, 2);
  EXPECT_EQ(runCli("lint scenarios/pick_cylinder.yaml").exit_code, 2);
  EXPECT_EQ(runCli("lint " + model_dir + "ur5e_yframes.urdf --package nonsense").exit_code, 2);
}

// run --record, then replay: the recording verifies bit for bit and renders; a damaged or
// foreign recording, or a changed scenario, is refused with exit 2 and says why.
TEST_F(CliTest, RecordReplayAndVerifyAndTheirBadInput) {
  const fs::path out = dir_ / "rec";
  const std::string scenario = (dir_ / "s.yaml").string();
  std::ofstream(scenario) << bundled_;
  ASSERT_EQ(runCli("run " + scenario + " --oracle --seed 2 --record --record-every 4 --out " + out.string()).exit_code, 0);
  ASSERT_TRUE(fs::exists(out / "recording"));
  CliRun r = runCli("replay " + out.string() + " --verify --frames " + (dir_ / "k.png").string() + " --plot " +
                    (dir_ / "p.png").string() + " --csv " + (dir_ / "j.csv").string() + " --video " +
                    (dir_ / "v.webm").string() + " --size 320x240");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("(every 4 step)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("verify: identical"), std::string::npos) << r.output;
  for (const char* f : {"k.png", "p.png", "j.csv", "v.webm"}) EXPECT_GT(fs::file_size(dir_ / f), 1000u) << f;

  // A cut recording: the byte offset. A recording from the future: the version.
  const std::string bytes = graspsim::testing::readText(out / "recording");
  std::ofstream(dir_ / "cut", std::ios::binary) << bytes.substr(0, bytes.size() - 10);
  r = runCli("replay " + (dir_ / "cut").string() + " --verify");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: at byte "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
  std::string future = bytes;
  future[8] = 9;
  std::ofstream(dir_ / "future", std::ios::binary) << future;
  r = runCli("replay " + (dir_ / "future").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("format version 9 is newer"), std::string::npos) << r.output;

  // The scenario changed since (a heavier can): refused, unless --force; then verify differs.
  std::string heavier = bundled_;
  replace(heavier, "mass: {uniform: [0.2, 0.4]}", "mass: {uniform: [0.5, 0.6]}");
  std::ofstream(scenario) << heavier;
  r = runCli("replay " + out.string() + " --verify");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("the scenario differs from the recorded one"), std::string::npos) << r.output;
  r = runCli("replay " + out.string() + " --verify --force");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("verify: DIFFERS"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the model built here differs"), std::string::npos) << r.output;

  r = runCli("replay " + out.string() + " --camera nowhere --force");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no camera 'nowhere' (it has: overview, "), std::string::npos) << r.output;
  EXPECT_EQ(runCli("replay " + out.string() + " --size 0x10").exit_code, 2);
  EXPECT_EQ(runCli("replay " + out.string() + " --video v.avi --force").exit_code, 2);
}

TEST_F(CliTest, RunPlansWithPerceptionAndExplainsTheTaskTree) {
  const fs::path out = dir_ / "task";
  const CliRun r = runCli("run scenarios/pick_cylinder.yaml --seed 4 --explain --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // --explain prints the stage tree, indented, with each stage's counts.
  EXPECT_NE(r.output.find("pick (SerialContainer) succeeded"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\n    grasp pose IK (Generator) succeeded"), std::string::npos) << r.output;
  const nlohmann::json j = nlohmann::json::parse(graspsim::testing::readText(out / "result.json"));
  EXPECT_EQ(j["outcome"], "success");
  EXPECT_EQ(j["task"]["name"], "pick");
  EXPECT_EQ(j["task"]["status"], "succeeded");
  EXPECT_FALSE(j["task"]["children"].empty());
  for (const char* key : {"name", "type", "status", "solutions", "failures", "time_ms", "min_cost", "max_cost", "comments"}) {
    EXPECT_TRUE(j["task"].contains(key)) << key;
  }
  EXPECT_TRUE(j["perception"]["gt_errors"][0]["detected"].get<bool>());
  EXPECT_GT(j["perception"]["grasp_scores"]["count"].get<int>(), 0);
  EXPECT_GT(j["wall_time_s"].get<double>(), 0.0);
  EXPECT_EQ(j["attempts"].size(), 1u);
}

TEST_F(CliTest, PlanWritesPlanningStatistics) {
  const fs::path out = dir_ / "plan";
  const CliRun r = runCli("plan scenarios/pick_cylinder.yaml --queries 4 --seed 2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(graspsim::testing::readText(out / "plan.json"));
  EXPECT_EQ(j["queries"], 4);
  EXPECT_EQ(j["solved"], 4);
  EXPECT_GT(j["median_ms"].get<double>(), 0.0);
  EXPECT_GE(j["p95_ms"].get<double>(), j["median_ms"].get<double>());
  EXPECT_GT(j["collision_check_us"].get<double>(), 0.0);
  EXPECT_EQ(j["ik"]["analytic"]["generating_found"], 4);
  const CliRun bad = runCli("plan scenarios/pick_cylinder.yaml --queries 1 --planner AStar --out " + out.string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("unknown planner 'AStar'"), std::string::npos) << bad.output;
}

// A robot beside a table whose top is 0.75 m above its base can never lift every link above
// the table: `plan` drew configurations forever (issue 16). Now a clear error, exit 2.
TEST_F(CliTest, PlanGivesUpWhenNoConfigurationClearsTheTable) {
  std::string text = bundled_;
  replace(text, "height: 0.0 ", "height: 0.75 ");
  replace(text, "base: {position: [0, 0, 0]", "base: {position: [-0.3, 0, 0]");
  std::ofstream(dir_ / "high.yaml") << text;
  const auto start = std::chrono::steady_clock::now();
  const CliRun r = runCli("plan " + (dir_ / "high.yaml").string() + " --queries 2 --out " + (dir_ / "p").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("high.yaml: error: found 0 of 4 collision-free arm configurations above the table top"),
            std::string::npos)
      << r.output;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(60));
}

TEST_F(CliTest, HelpAndUsageErrors) {
  EXPECT_EQ(runCli("--help").exit_code, 0);
  const CliRun help = runCli("run --help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* option : {"--seed", "--out", "--oracle"}) {
    EXPECT_NE(help.output.find(option), std::string::npos) << option;
  }
  EXPECT_EQ(runCli("").exit_code, 2);
  EXPECT_EQ(runCli("run").exit_code, 2);
  EXPECT_EQ(runCli("run scenarios/pick_cylinder.yaml --oracle --no-such-option").exit_code, 2);
  const CliRun missing = runCli("run /nonexistent/scenario.yaml --oracle");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("/nonexistent/scenario.yaml"), std::string::npos) << missing.output;
}

}  // namespace
