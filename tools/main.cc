// graspsim: command-line entry point.
//
//   graspsim run SCENARIO [--seed N] [--out DIR] [--oracle] [--explain] [--record [--record-every K]]
//   graspsim replay DIR [--video FILE] [--frames FILE] [--plot FILE] [--csv FILE] [--camera NAME]
//                   [--fps F] [--size WxH] [--shadows] [--verify] [--scenario FILE] [--force]
//   graspsim perceive INPUT [--seed N] [--out DIR]
//   graspsim plan SCENARIO [--queries N] [--seed S] [--planner NAME] [--budget S] [--out DIR]
//   graspsim batch SCENARIO_OR_SUITE... [--seeds RANGES] [--workers N] [--out DIR] [--timeout-s T]
//                  [--resume] [--keep all|failures|none] [--record all|failures|none] [--shard I/N]
//                  [--junit FILE] [--html FILE]
//                  [--write-baseline FILE] [--quiet]
//   graspsim compare BASELINE CANDIDATE [--alpha A] [--max-drop P] [--exact] [--junit FILE] [--out FILE]
//   graspsim merge DIR... --out DIR [--allow-missing] [--junit FILE] [--html FILE] [--write-baseline FILE]
//
// Exit codes: 0 success (perceive: it ran; plan: all solved; batch: every episode ran; compare:
// no regression), 1 the episode (a query) failed or compare found a regression, 2 bad input or
// usage, 3 an internal error, 130 (143) a batch interrupted by Ctrl-C (SIGTERM).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <map>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <thread>

#include "perception/cloud.h"
#include "perception/ply_io.h"
#include "record/recorder.h"
#include "record/replay.h"
#include "robot_files/robot_lint.h"
#include "runner/episode.h"
#include "runner/task_builder.h"
#include "scenario/scenario.h"
#include "sim/mujoco_setup.h"
#include "sim/scene.h"
#include "tools/batch_command.h"
#include "tools/cli_support.h"
#include "tools/overlay.h"
#include "tools/perceive.h"
#include "tools/plan_command.h"
#include "tools/replay_command.h"

namespace {

namespace fs = std::filesystem;
using namespace graspsim;

constexpr int kExitSuccess = 0, kExitEpisodeFailed = 1, kExitBadInput = 2, kExitInternalError = 3;

// Writes rgb.png, depth.png (16-bit, millimetres, 0 = no return), cloud.ply (world frame), and
// overlay.png with perception's findings (`seen`, may be null) and its thumbnail thumb.jpg.
void writeFrame(const sim::RgbdFrame& f, const perception::PerceptionResult* seen, const fs::path& dir) {
  const int W = f.intrinsics.width, H = f.intrinsics.height;
  cv::Mat rgb(H, W, CV_8UC3, const_cast<uint8_t*>(f.rgb.data())), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::Mat depth_mm(H, W, CV_16UC1);
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const double z = f.depth[static_cast<size_t>(v) * W + u] * 1000.0;
      depth_mm.at<uint16_t>(v, u) = static_cast<uint16_t>(std::clamp(std::lround(z), 0L, 65535L));
    }
  }
  runner::writeImage(bgr, (dir / "rgb.png").string());
  runner::writeImage(depth_mm, (dir / "depth.png").string());
  const cv::Mat overlay = runner::overlayImage(f, seen);
  runner::writeImage(overlay, (dir / "overlay.png").string());
  runner::writeThumbnail(overlay, (dir / "thumb.jpg").string());
  const perception::Intrinsics K{W, H, f.intrinsics.fx, f.intrinsics.fy, f.intrinsics.cx, f.intrinsics.cy};
  perception::writePly((dir / "cloud.ply").string(),
                       perception::cloudFromDepth(f.depth.data(), f.rgb.data(), K, f.X_WC));
}

void writeJson(const nlohmann::json& j, const fs::path& file) {
  std::ofstream out(file);
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

struct RunArgs {
  std::string scenario;
  std::optional<uint64_t> seed;
  std::string out = "out/run";
  bool oracle = false;
  bool explain = false;
  bool record = false;
  int record_every = 1;
};

// Test-only fault injection for `graspsim batch`'s crash and hang isolation: GRASPSIM_FAULT is
// a comma-separated list of crash:SCENARIO:SEED and hang:SCENARIO:SEED; the matching episode
// raises SIGSEGV or sleeps forever. Unset in normal use.
void injectFault(const std::string& scenario, uint64_t seed) {
  const char* spec = std::getenv("GRASPSIM_FAULT");
  if (spec == nullptr) return;
  std::stringstream list(spec);
  std::string item;
  while (std::getline(list, item, ',')) {
    const std::string suffix = ":" + scenario + ":" + std::to_string(seed);
    if (item == "crash" + suffix) {
      std::signal(SIGSEGV, SIG_DFL);  // death by the signal, even where a sanitizer handles it
      std::raise(SIGSEGV);
    }
    if (item == "hang" + suffix) {
      for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
    }
  }
}

enum class Which { kAll, kFailures, kNone };  // which episodes keep their images, or a recording

// Runs one episode and writes DIR/result.json and the images; nullopt, with the reason on stderr,
// for input the scenario's validation could not catch (a scene that cannot be sampled) and for
// results that cannot be written (a full disk).
// With record_every > 0 it also records the episode into DIR/recording, every record_every-th
// control step.
std::optional<runner::EpisodeResult> runInto(const scenario::Scenario& scenario, uint64_t seed, runner::WorldSource world,
                                             const fs::path& dir, Which images, int record_every = 0) {
  injectFault(scenario.name, seed);
  fs::create_directories(dir);
  runner::EpisodeResult result;
  std::optional<record::FileSink> sink;
  std::optional<record::Recorder> recorder;
  if (record_every > 0) {
    sink.emplace((dir / "recording").string());
    recorder.emplace(*sink, scenario, seed, world, record::RecorderOptions{.stride = record_every});
  }
  try {
    result = runner::runEpisode(scenario, seed,
                                {.capture = images != Which::kNone,
                                 .world = world,
                                 .observer = recorder ? &*recorder : nullptr});
  } catch (const runner::TaskBuildError& e) {
    std::cerr << e.what() << "\n";
    return std::nullopt;
  } catch (const std::invalid_argument& e) {
    std::cerr << e.what() << "\n";
    return std::nullopt;
  } catch (const scenario::SampleError& e) {
    std::cerr << e.what() << "\n";
    return std::nullopt;
  } catch (const sim::SceneError& e) {
    std::cerr << e.what() << "\n";
    return std::nullopt;
  }
  for (const std::string& note : result.model_notes) std::cerr << note << "\n";
  if (sink) {
    try {
      sink->close();
    } catch (const std::runtime_error& e) {
      std::cerr << e.what() << " (the recording is incomplete; the episode's result stands)\n";
    }
  }
  try {
    writeJson(runner::toJson(result), dir / "result.json");
    if (result.has_frame && (images == Which::kAll || (images == Which::kFailures && !result.success()))) {
      writeFrame(result.frame, result.first_seen ? &*result.first_seen : nullptr, dir);
    }
  } catch (const std::runtime_error& e) {  // a full disk or an unwritable --out
    std::cerr << "error: " << e.what() << ": the episode's results are incomplete\n";
    return std::nullopt;
  }
  return result;
}

// After a recorded episode of a batch: a failure's recording gets its keyframe sheet and video
// for the report; a success's recording is dropped unless every recording is kept. A picture
// that cannot be made is a warning in the episode's stderr.txt, not a failed episode.
void keepRecording(const scenario::Scenario& scenario, const fs::path& dir, bool success, Which recordings) {
  const fs::path file = dir / "recording";
  if (success) {
    if (recordings != Which::kAll) fs::remove(file);
    return;
  }
  try {
    const record::Recording rec = record::readRecording(file.string());
    record::Replay replay(rec, scenario, {});
    replay.writeKeyframes((dir / "keyframes.jpg").string());
    replay.writeVideo((dir / "video.mp4").string());
  } catch (const std::exception& e) {
    std::cerr << "warning: the recording's pictures were not made: " << e.what() << "\n";
  }
}

// `graspsim worker --keep K --record R [--oracle]`, started by `graspsim batch`: reads "SEED<tab>DIR<tab>SCENARIO"
// lines on stdin, runs each episode into DIR (its stderr into DIR/stderr.txt), answers "done"
// or "error: ..." a line on stdout, and exits at the end of its input.
int worker(const std::string& keep, const std::string& record, bool oracle) {
  const runner::WorldSource world = oracle ? runner::WorldSource::kGroundTruth : runner::WorldSource::kPerception;
  const Which images = keep == "all" ? Which::kAll : keep == "none" ? Which::kNone : Which::kFailures;
  const Which recordings = record == "all" ? Which::kAll : record == "none" ? Which::kNone : Which::kFailures;
  std::map<std::string, scenario::Scenario> scenarios;  // loaded once per worker
  runner::keepFreedMemory();
  std::string line;
  while (std::getline(std::cin, line)) {
    const std::size_t a = line.find('\t'), b = line.find('\t', a + 1);
    if (a == std::string::npos || b == std::string::npos) {
      std::cout << "error: malformed job line" << std::endl;
      continue;
    }
    const uint64_t seed = std::stoull(line.substr(0, a));
    const fs::path dir = line.substr(a + 1, b - a - 1);
    const std::string file = line.substr(b + 1);
    fs::create_directories(dir);
    std::fflush(stderr);
    const int err = ::open((dir / "stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (err >= 0) {
      ::dup2(err, STDERR_FILENO);
      ::close(err);
    }
    auto it = scenarios.find(file);
    if (it == scenarios.end()) {
      std::optional<scenario::Scenario> loaded = runner::loadScenarioOrReport(file);
      if (!loaded) {
        std::cout << "error: the scenario does not load" << std::endl;
        continue;
      }
      it = scenarios.emplace(file, std::move(*loaded)).first;
    }
    const std::optional<runner::EpisodeResult> ran =
        runInto(it->second, seed, world, dir, images, recordings == Which::kNone ? 0 : 1);
    if (ran && recordings != Which::kNone) keepRecording(it->second, dir, ran->success(), recordings);
    const bool ok = ran.has_value();
    std::cout << (ok ? "done" : "error: the episode could not run (its stderr says why)") << std::endl;
  }
  return kExitSuccess;
}

int run(const RunArgs& args) {
  const std::optional<scenario::Scenario> loaded = runner::loadScenarioOrReport(args.scenario);
  if (!loaded) return kExitBadInput;
  const scenario::Scenario& scenario = *loaded;
  if (!args.oracle && runner::reportPerceptionErrors(scenario)) return kExitBadInput;
  const uint64_t seed = args.seed.value_or(scenario.seed);
  const fs::path dir(args.out);
  const runner::WorldSource world = args.oracle ? runner::WorldSource::kGroundTruth : runner::WorldSource::kPerception;
  const std::optional<runner::EpisodeResult> ran =
      runInto(scenario, seed, world, dir, Which::kAll, args.record ? args.record_every : 0);
  if (!ran) return kExitBadInput;
  const runner::EpisodeResult& result = *ran;
  if (args.explain) {
    if (!result.task_text.empty()) {
      std::cout << result.task_text;
    } else if (result.failure) {
      const runner::FailureCause& f = *result.failure;
      std::cout << fmt::format("no task was planned: {} failure ({}) at '{}': {}\n", runner::layerName(f.layer()),
                               runner::reasonName(f.reason), f.stage, f.message);
    }
  }
  std::string figures = fmt::format("sim {:.2f} s, wall {:.2f} s", result.sim_time_s, result.wall_time_s);
  const auto mm = [&](const char* metric, const char* label) {
    if (result.metrics.count(metric)) figures += fmt::format(", {} {:.1f} mm", label, result.metrics.at(metric) * 1000);
  };
  mm("lift_height_m", "lift");
  mm("max_slip_m", "slip");
  mm("place_error_m", "place error");
  std::cout << fmt::format("{} seed {}: {}{}{} ({}) -> {}\n", scenario.name, seed, runner::outcomeName(result.outcome()),
                           result.message().empty() ? "" : ": ", result.message(), figures,
                           (dir / "result.json").string());
  if (args.record && fs::exists(dir / "recording")) {
    std::cout << "recording -> " << (dir / "recording").string() << " (graspsim replay " << dir.string() << ")\n";
  }
  return result.success() ? kExitSuccess : kExitEpisodeFailed;
}

}  // namespace

// `graspsim lint`: findings one a line, then a count; exit 0 / 1 errors / 2 unreadable.
int lint(const std::string& file, const std::vector<std::string>& packages) {
  robot_files::LintOptions options;
  for (const std::string& p : packages) {
    const size_t eq = p.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == p.size()) {
      std::cerr << "graspsim lint: error: --package takes NAME=DIR, got '" << p << "'\n";
      return kExitBadInput;
    }
    options.packages[p.substr(0, eq)] = p.substr(eq + 1);
  }
  const robot_files::LintReport report = robot_files::lintRobotFile(file, options);
  for (const robot_files::LintFinding& f : report.findings) std::cout << f.str() << "\n";
  if (!report.readable) return kExitBadInput;
  const int errors = report.errors();
  const int warnings = static_cast<int>(report.findings.size()) - errors;
  std::cout << file << ": " << report.kind << ", " << errors << " error" << (errors == 1 ? "" : "s") << ", " << warnings
            << " warning" << (warnings == 1 ? "" : "s") << "\n";
  return errors > 0 ? 1 : kExitSuccess;
}

int main(int argc, char** argv) {
  if (const std::string mismatch = sim::mujocoVersionMismatch(); !mismatch.empty()) {
    std::cerr << "graspsim: error: " << mismatch << "\n";
    return kExitBadInput;
  }
  sim::throwOnMujocoErrors();
  CLI::App app{"graspsim: headless robot grasping scenarios in MuJoCo (no ROS, GPU or display)"};
  app.require_subcommand(1);

  RunArgs run_args;
  CLI::App* run_cmd = app.add_subcommand(
      "run", "Run one grasping episode of a scenario and judge it physically.\n"
             "Writes DIR/result.json, DIR/rgb.png, DIR/depth.png (16-bit mm) and DIR/cloud.ply.\n"
             "Exit code: 0 success, 1 the episode failed, 2 bad input or usage.");
  run_cmd->add_option("scenario", run_args.scenario, "Scenario YAML file (e.g. scenarios/pick_cylinder.yaml)")
      ->required();
  run_cmd->add_option("--seed", run_args.seed,
                      "Seed of the episode's random draws (default: the scenario's 'seed')");
  run_cmd->add_option("--out", run_args.out, "Output directory (created if missing)")
      ->capture_default_str();
  run_cmd->add_flag("--oracle", run_args.oracle,
                    "Tell the planner the truth (true objects, grasps on the true target) instead of what perception found");
  run_cmd->add_flag("--explain", run_args.explain,
                    "Print the planned task tree (every stage's solutions, failures and comments), or the\n"
                    "failure's cause when nothing was planned");
  run_cmd->add_flag("--record", run_args.record,
                    "Also write DIR/recording: the state at every control step, the stages, the planned\n"
                    "trajectories and the result, for `graspsim replay`");
  run_cmd->add_option("--record-every", run_args.record_every, "Record every K-th control step (with --record)")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();

  runner::ReplayArgs replay_args;
  CLI::App* replay_cmd = app.add_subcommand(
      "replay", "Show what a recorded episode (run --record) did, from its recorded states, without\n"
                "simulating: a video, a keyframe sheet, a plot of planned against executed joint angles,\n"
                "a CSV of the joint states. --verify simulates it again and compares every state bit for bit.\n"
                "Exit code: 0 done (verify: identical), 1 verify found a difference, 2 bad input.");
  replay_cmd->add_option("dir", replay_args.dir, "Episode directory (holding 'recording') or recording file")
      ->required();
  replay_cmd->add_option("--video", replay_args.video, "Write a video: FILE.mp4 (H.264) or FILE.webm (VP9)");
  replay_cmd->add_option("--frames", replay_args.frames, "Write a keyframe sheet (PNG): each stage's start and the end");
  replay_cmd->add_option("--plot", replay_args.plot, "Write the motion plot (PNG): planned against executed");
  replay_cmd->add_option("--csv", replay_args.csv, "Write the recorded joint states as CSV");
  replay_cmd->add_option("--camera", replay_args.camera, "A scene camera's name, or overview")->capture_default_str();
  replay_cmd->add_option("--fps", replay_args.fps, "Video frames per second of sim time")->capture_default_str();
  replay_cmd->add_option("--size", replay_args.size, "Video and keyframe size, WxH")->capture_default_str();
  replay_cmd->add_flag("--shadows", replay_args.shadows, "Cast shadows (a 1024 shadow map; about half the frame rate)");
  replay_cmd->add_flag("--verify", replay_args.verify,
                       "Simulate the episode again from its scenario and seed and compare every recorded state");
  replay_cmd->add_option("--scenario", replay_args.scenario, "The scenario file (default: the path recorded)");
  replay_cmd->add_flag("--force", replay_args.force,
                       "Go on when the scenario or the model differs from the recorded one");

  runner::PerceiveArgs perceive_args;
  CLI::App* perceive_cmd = app.add_subcommand(
      "perceive", "Find objects (cylinders, boxes) and grasps in a point cloud or in a scenario's rendered camera.\n"
                  "INPUT is a .pcd/.ply cloud in the camera frame, or a scenario .yaml whose first\n"
                  "camera renders the sampled scene (world frame, scored against the true objects).\n"
                  "Writes DIR/perception.json, and DIR/overlay.png for a scenario.\n"
                  "Exit code: 0 it ran (even if nothing was found), 2 bad input or usage.");
  perceive_cmd->add_option("input", perceive_args.input, "Cloud (.pcd, .ply) or scenario (.yaml) file")
      ->required();
  perceive_cmd->add_option("--seed", perceive_args.seed,
                           "Seed of the scene sample, camera noise and RANSAC (default: the scenario's "
                           "'seed', 1 for a cloud)");
  perceive_cmd->add_option("--out", perceive_args.out, "Output directory (created if missing)")
      ->capture_default_str();

  runner::PlanArgs plan_args;
  CLI::App* plan_cmd = app.add_subcommand(
      "plan", "Plan random collision-free start/goal queries in a scenario's scene (OMPL over\n"
              "MuJoCo collision checking; the scenario's objects are known obstacles) and report\n"
              "planning times, collision-check cost and IK statistics in DIR/plan.json.\n"
              "Exit code: 0 all queries solved, 1 some failed, 2 bad input or usage.");
  plan_cmd->add_option("scenario", plan_args.scenario, "Scenario YAML file")->required();
  plan_cmd->add_option("--queries", plan_args.queries, "Number of start/goal queries")->capture_default_str();
  plan_cmd->add_option("--seed", plan_args.seed, "Seed of the scene sample, the queries and the planner "
                                                 "(default: the scenario's 'seed')");
  plan_cmd->add_option("--planner", plan_args.planner, "RRTConnect, RRTstar, PRM, BiTRRT or KPIECE1")
      ->capture_default_str();
  plan_cmd->add_option("--budget", plan_args.time_budget_s, "Time budget per query, s")->capture_default_str();
  plan_cmd->add_option("--out", plan_args.out, "Output directory (created if missing)")->capture_default_str();

  runner::BatchArgs batch_args;
  CLI::App* batch_cmd = app.add_subcommand(
      "batch", "Run many seeds of scenarios and suites, each episode in its own process, N at a time.\n"
               "Appends DIR/episodes.jsonl as episodes end, writes DIR/summary.json (rates with Wilson\n"
               "intervals, sorted by scenario and seed) and DIR/<scenario>/<seed>/result.json.\n"
               "A crashed episode is 'crashed', one past --timeout-s 'hung'; the batch goes on.\n"
               "Exit code: 0 every episode ran (whatever its outcome), 2 bad input, 130 interrupted (143: SIGTERM).");
  batch_cmd->add_option("inputs", batch_args.inputs,
                        "Scenario YAML files, or suite YAML files: a list of {scenario: FILE, seeds: RANGES}")
      ->required();
  batch_cmd->add_option("--seeds", batch_args.seeds, "Seeds of the scenario arguments, like 1-200 or 1,5,9-12");
  batch_cmd->add_option("--workers", batch_args.workers, "Episodes at a time (default: the number of cores)");
  batch_cmd->add_option("--out", batch_args.out, "Batch directory")->capture_default_str();
  batch_cmd->add_option("--timeout-s", batch_args.timeout_s, "Wall-clock limit of one episode, s; past it the "
                                                             "episode is killed and is 'hung'")
      ->capture_default_str();
  batch_cmd->add_flag("--resume", batch_args.resume, "Continue the batch in DIR: run only the episodes it lacks");
  batch_cmd->add_option("--keep", batch_args.keep, "Which episodes keep their images: all, failures or none")
      ->capture_default_str();
  batch_cmd->add_option("--record", batch_args.record,
                        "Which episodes keep a recording (see run --record) and, when they failed, a keyframe\n"
                        "sheet and a video for the report: all, failures or none")
      ->capture_default_str();
  batch_cmd->add_option("--junit", batch_args.junit,
                        "Also write JUnit XML: a testsuite per scenario, a testcase per seed");
  batch_cmd->add_option("--html", batch_args.html, "The HTML report (default: DIR/report.html)");
  batch_cmd->add_flag("--oracle", batch_args.oracle,
                      "Every episode as `graspsim run --oracle`: the planner is told the truth");
  batch_cmd->add_option("--shard", batch_args.shard,
                        "Run only shard I of N (0 <= I < N) of the episodes, for cluster arrays; "
                        "`graspsim merge` joins the shards");
  batch_cmd->add_option("--write-baseline", batch_args.baseline,
                        "Also write a baseline file of the results, for `graspsim compare`");
  batch_cmd->add_flag("--quiet", batch_args.quiet, "No progress lines, no final table");

  runner::CompareArgs compare_args;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare", "Did the candidate make grasping worse than the baseline? Per scenario, on the seeds\n"
                 "both ran: the paired table, the exact McNemar test, Wilson intervals of both rates and\n"
                 "the Newcombe interval of the difference; the regressed seeds with the command that\n"
                 "re-runs each. Writes compare.json.\n"
                 "Exit code: 0 pass, 1 regression, 2 bad input.");
  compare_cmd->add_option("baseline", compare_args.baseline, "Batch directory or baseline file")->required();
  compare_cmd->add_option("candidate", compare_args.candidate, "Batch directory or baseline file")->required();
  compare_cmd->add_option("--alpha", compare_args.alpha, "Significance of the test")->capture_default_str();
  compare_cmd->add_option("--max-drop", compare_args.max_drop,
                          "Also a regression: a rate drop beyond this fraction (0.05 = 5 points)");
  compare_cmd->add_flag("--exact", compare_args.exact,
                        "Also a regression: any seed whose outcome changed, either way, or that the baseline\n"
                        "lacks (episodes are deterministic: the gate for a few seeds)");
  compare_cmd->add_option("--junit", compare_args.junit, "Also write JUnit XML: a testcase per scenario");
  compare_cmd->add_option("--out", compare_args.out,
                          "compare.json (default: in CANDIDATE when it is a directory, else here)");

  runner::MergeArgs merge_args;
  CLI::App* merge_cmd = app.add_subcommand(
      "merge", "Join the shards of a suite (batch directories) into one batch: episodes.jsonl,\n"
               "summary.json, report.html. Exit code: 0 merged; 2 an overlap, a changed scenario,\n"
               "or missing episodes (unless --allow-missing).");
  merge_cmd->add_option("dirs", merge_args.dirs, "Batch directories")->required();
  merge_cmd->add_option("--out", merge_args.out, "The merged batch directory")->required();
  merge_cmd->add_flag("--allow-missing", merge_args.allow_missing, "Merge even when episodes of the suite are missing");
  merge_cmd->add_option("--junit", merge_args.junit, "Also write JUnit XML");
  merge_cmd->add_option("--html", merge_args.html, "The HTML report (default: OUT/report.html)");
  merge_cmd->add_option("--write-baseline", merge_args.baseline, "Also write a baseline file");
  merge_cmd->add_flag("--quiet", merge_args.quiet, "No final table");

  std::string lint_file;
  std::vector<std::string> lint_packages;
  CLI::App* lint_cmd = app.add_subcommand(
      "lint", "Check a robot description (URDF or MJCF) for the known traps, each at its line:\n"
              "inertials, limits, efforts, collision against visual geometry, mesh files, mimic\n"
              "joints, non-URDF attributes, the link tree; for MJCF keywords newer than MuJoCo 2.2\n"
              "and MuJoCo's own compile. Exit code: 0 no errors (warnings allowed), 1 errors,\n"
              "2 the file is unreadable.");
  lint_cmd->add_option("file", lint_file, "ROBOT.urdf or ROBOT.xml")->required();
  lint_cmd->add_option("--package", lint_packages,
                       "NAME=DIR: where package://NAME/ points (default: an ancestor folder named NAME)");

  // Started by `graspsim batch` only; not listed in --help.
  std::string worker_keep = "failures", worker_record = "none";
  CLI::App* worker_cmd = app.add_subcommand("worker", "")->group("");
  worker_cmd->add_option("--keep", worker_keep)->check(CLI::IsMember({"all", "failures", "none"}));
  worker_cmd->add_option("--record", worker_record)->check(CLI::IsMember({"all", "failures", "none"}));
  bool worker_oracle = false;
  worker_cmd->add_flag("--oracle", worker_oracle);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitSuccess : kExitBadInput;
  }
  try {
    if (run_cmd->parsed()) return run(run_args);
    if (perceive_cmd->parsed()) return runner::perceiveCommand(perceive_args);
    if (plan_cmd->parsed()) return runner::planCommand(plan_args);
    if (batch_cmd->parsed()) return runner::batchCommand(batch_args);
    if (compare_cmd->parsed()) return runner::compareCommand(compare_args);
    if (merge_cmd->parsed()) return runner::mergeCommand(merge_args);
    if (replay_cmd->parsed()) return runner::replayCommand(replay_args);
    if (worker_cmd->parsed()) return worker(worker_keep, worker_record, worker_oracle);
    if (lint_cmd->parsed()) return lint(lint_file, lint_packages);
  } catch (const std::exception& e) {
    // Bad input is reported where it is read; anything else reaching here is our bug.
    std::cerr << "graspsim: internal error: " << e.what() << "\n";
    return kExitInternalError;
  }
  return kExitSuccess;
}
