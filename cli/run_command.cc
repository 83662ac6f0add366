#include "cli/run_command.h"

#include <fmt/format.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "cli/errors.h"
#include "cli/json_file.h"
#include "cli/overlay.h"
#include "perception/cloud.h"
#include "perception/ply_io.h"
#include "record/recorder.h"
#include "runner/run_episode.h"

namespace graspsim::cli {
namespace {

namespace fs = std::filesystem;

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
  writeImage(bgr, (dir / "rgb.png").string());
  writeImage(depth_mm, (dir / "depth.png").string());
  const cv::Mat overlay = overlayImage(f, seen);
  writeImage(overlay, (dir / "overlay.png").string());
  writeThumbnail(overlay, (dir / "thumb.jpg").string());
  perception::writePly((dir / "cloud.ply").string(),
                       perception::cloudFromDepth(f.depth.data(), f.rgb.data(), f.intrinsics, f.X_WC));
}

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

}  // namespace

CLI::App* addRunCommand(CLI::App& app, RunArgs& args) {
  CLI::App* cmd =
      app.add_subcommand("run",
                         "Run one grasping episode of a scenario and judge it physically.\n"
                         "Writes DIR/result.json, DIR/rgb.png, DIR/depth.png (16-bit mm) and DIR/cloud.ply.\n"
                         "Exit code: 0 success, 1 the episode failed, 2 bad input or usage.");
  cmd->add_option("scenario", args.scenario, "Scenario YAML file (e.g. scenarios/pick_cylinder.yaml)")->required();
  cmd->add_option("--seed", args.seed, "Seed of the episode's random draws (default: the scenario's 'seed')");
  cmd->add_option("--out", args.out, "Output directory (created if missing)")->capture_default_str();
  cmd->add_flag(
      "--oracle", args.oracle,
      "Tell the planner the truth (true objects, grasps on the true target) instead of what perception found");
  cmd->add_flag("--explain", args.explain,
                "Print the planned task tree (every stage's solutions, failures and comments), or the\n"
                "failure's cause when nothing was planned");
  cmd->add_flag("--record", args.record,
                "Also write DIR/recording: the state at every control step, the stages, the planned\n"
                "trajectories and the result, for `graspsim replay`");
  cmd->add_option("--record-every", args.record_every, "Record every K-th control step (with --record)")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  return cmd;
}

std::optional<runner::EpisodeResult> runInto(const scenario::Scenario& scenario, uint64_t seed,
                                             runner::WorldSource world, const fs::path& dir, Which images,
                                             int record_every) {
  injectFault(scenario.name, seed);
  fs::create_directories(dir);
  runner::EpisodeResult result;
  std::optional<record::FileSink> sink;
  std::optional<record::Recorder> recorder;
  if (record_every > 0) {
    sink.emplace((dir / "recording").string());
    recorder.emplace(*sink, scenario, seed, world, record::RecorderOptions{.stride = record_every});
  }
  const bool ran = reportRunErrors([&] {
    result = runner::runEpisode(scenario, seed,
                                {.capture = images != Which::kNone,
                                 .world = world,
                                 .observer = recorder ? &*recorder : nullptr});
  });
  if (!ran) return std::nullopt;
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

int runCommand(const RunArgs& args) {
  const std::optional<scenario::Scenario> loaded = loadScenarioOrReport(args.scenario);
  if (!loaded) return kExitBadInput;
  const scenario::Scenario& scenario = *loaded;
  if (!args.oracle && reportPerceptionErrors(scenario)) return kExitBadInput;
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
  std::cout << fmt::format("{} seed {}: {}{}{} ({}) -> {}\n", scenario.name, seed,
                           runner::outcomeName(result.outcome()), result.message().empty() ? "" : ": ",
                           result.message(), figures, (dir / "result.json").string());
  if (args.record && fs::exists(dir / "recording")) {
    std::cout << "recording -> " << (dir / "recording").string() << " (graspsim replay " << dir.string() << ")\n";
  }
  return result.success() ? kExitSuccess : kExitFailed;
}

}  // namespace graspsim::cli
