#include "cli/replay_command.h"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "cli/errors.h"
#include "common/sha256.h"
#include "record/recorder.h"
#include "record/recording.h"
#include "record/replay.h"
#include "record/verify.h"
#include "runner/task_builder.h"

namespace graspsim::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kExitDiffers = kExitFailed;

bool parseSize(const std::string& text, int& w, int& h) {
  const std::size_t x = text.find('x');
  if (x == std::string::npos) return false;
  try {
    std::size_t a = 0, b = 0;
    w = std::stoi(text.substr(0, x), &a);
    h = std::stoi(text.substr(x + 1), &b);
    return a == x && b == text.size() - x - 1 && w >= 16 && h >= 16 && w <= 4096 && h <= 4096 && w % 2 == 0 &&
           h % 2 == 0;
  } catch (const std::exception&) {
    return false;
  }
}

int replayRecording(const ReplayArgs& args, const record::Recording& rec, const fs::path& file, int width, int height);

}  // namespace

int replayCommand(const ReplayArgs& args) {
  int width = 0, height = 0;
  if (!parseSize(args.size, width, height)) {
    std::cerr << "--size: error: '" << args.size << "' is not WxH with even sides in [16, 4096]\n";
    return kExitBadInput;
  }
  if (!(args.fps >= 1 && args.fps <= 240)) {
    std::cerr << "--fps: error: " << args.fps << " is not in [1, 240]\n";
    return kExitBadInput;
  }
  const fs::path file = fs::is_directory(args.dir) ? fs::path(args.dir) / "recording" : fs::path(args.dir);
  record::Recording rec;
  try {
    rec = record::readRecording(file.string());
  } catch (const record::RecordingError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    return replayRecording(args, rec, file, width, height);
  } catch (const nlohmann::json::exception& e) {
    // The format is readable, but a header field or an event is not what graspsim writes.
    std::cerr << file.string() << ": error: the recording's header or events are not as graspsim writes them: "
              << e.what() << "\n";
    return kExitBadInput;
  }
}

namespace {

int replayRecording(const ReplayArgs& args, const record::Recording& rec, const fs::path& file, int width,
                    int height) {
  const std::string scenario_file = args.scenario.empty() ? rec.header.value("scenario", "") : args.scenario;
  if (scenario_file.empty()) {
    std::cerr << file.string() << ": error: the recording names no scenario; give --scenario\n";
    return kExitBadInput;
  }
  const std::optional<scenario::Scenario> scenario = loadScenarioOrReport(scenario_file);
  if (!scenario) return kExitBadInput;
  const std::string hash = common::sha256OfFile(scenario_file), recorded_hash = rec.header.value("scenario_sha256", "");
  if (hash != recorded_hash) {
    std::cerr << fmt::format("{}: {}: the scenario differs from the recorded one (sha256 {} recorded, {} here){}\n",
                             scenario_file, args.force ? "warning" : "error", recorded_hash.substr(0, 12),
                             hash.substr(0, 12), args.force ? "; going on (--force)" : "; --force replays anyway");
    if (!args.force) return kExitBadInput;
  }
  if (!rec.complete) {
    std::cerr << file.string() << ": warning: the recording is incomplete (its process died); replaying the "
              << rec.steps.size() << " states it holds\n";
  }

  std::unique_ptr<record::Replay> replay;
  const record::ReplayOptions options{args.camera, width, height, args.fps, args.shadows ? 1024 : 0};
  if (!reportRunErrors([&] { replay = std::make_unique<record::Replay>(rec, *scenario, options); },
                       file.string() + ": error: ")) {
    return kExitBadInput;
  }
  const std::string model_hash = replay->modelSha256(), recorded_model = rec.header.value("model_sha256", "");
  if (model_hash != recorded_model) {
    std::cerr << fmt::format("{}: {}: the model built here differs from the recorded one (sha256 {} recorded, {} "
                             "here: another robot model, MuJoCo or scenario){}\n",
                             file.string(), args.force ? "warning" : "error", recorded_model.substr(0, 12),
                             model_hash.substr(0, 12), args.force ? "; going on (--force)" : "; --force replays anyway");
    if (!args.force) return kExitBadInput;
  }

  try {
    const std::vector<record::StageSpan> spans = record::stageSpans(rec);
    std::cout << fmt::format("{}: {} seed {}, {} states over {:.3f} s (every {} step), {} stages\n", file.string(),
                             rec.header.value("scenario_name", ""), rec.header.value("seed", 0), rec.steps.size(),
                             rec.steps.back().time - rec.steps.front().time, rec.header.value("stride", 1),
                             spans.size());
    if (!args.video.empty()) {
      const auto t = Clock::now();
      const std::size_t frames = replay->writeVideo(args.video);
      const double s = std::chrono::duration<double>(Clock::now() - t).count();
      std::cout << fmt::format("video: {} frames at {}x{}, {:.0f} frames/s rendered and encoded -> {}\n", frames, width,
                               height, frames / s, args.video);
    }
    if (!args.frames.empty()) {
      replay->writeKeyframes(args.frames);
      std::cout << "keyframes -> " << args.frames << "\n";
    }
    if (!args.plot.empty()) {
      record::writeMotionPlot(rec, args.plot);
      std::cout << "motion plot -> " << args.plot << "\n";
    }
    if (!args.csv.empty()) {
      record::writeJointCsv(rec, args.csv);
      std::cout << "joint states -> " << args.csv << "\n";
    }
  } catch (const std::runtime_error& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << file.string() << ": error: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (args.verify) {
    const auto t = Clock::now();
    record::VerifyResult v;
    // std::invalid_argument: a stride below 1, a scenario that cannot run.
    if (!reportRunErrors([&] { v = record::verifyRecording(rec, *scenario); },
                         file.string() + ": error: cannot verify: ")) {
      return kExitBadInput;
    }
    const double s = std::chrono::duration<double>(Clock::now() - t).count();
    if (v.identical) {
      std::cout << fmt::format("verify: identical: {} states and {} events match bit for bit ({:.1f} s)\n",
                               v.steps_compared, v.events_compared, s);
    } else {
      std::cout << fmt::format("verify: DIFFERS after {} matching states and {} events: {}\n", v.steps_compared,
                               v.events_compared, v.difference);
      return kExitDiffers;
    }
  }
  return kExitSuccess;
}

}  // namespace

CLI::App* addReplayCommand(CLI::App& app, ReplayArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Show what a recorded episode (run --record) did, from its recorded states, without\n"
      "simulating: a video, a keyframe sheet, a plot of planned against executed joint angles,\n"
      "a CSV of the joint states. --verify simulates it again and compares every state bit for bit.\n"
      "Exit code: 0 done (verify: identical), 1 verify found a difference, 2 bad input.");
  cmd->add_option("dir", args.dir, "Episode directory (holding 'recording') or recording file")->required();
  cmd->add_option("--video", args.video, "Write a video: FILE.mp4 (H.264) or FILE.webm (VP9)");
  cmd->add_option("--frames", args.frames, "Write a keyframe sheet (PNG): each stage's start and the end");
  cmd->add_option("--plot", args.plot, "Write the motion plot (PNG): planned against executed");
  cmd->add_option("--csv", args.csv, "Write the recorded joint states as CSV");
  cmd->add_option("--camera", args.camera, "A scene camera's name, or overview")->capture_default_str();
  cmd->add_option("--fps", args.fps, "Video frames per second of sim time")->capture_default_str();
  cmd->add_option("--size", args.size, "Video and keyframe size, WxH")->capture_default_str();
  cmd->add_flag("--shadows", args.shadows, "Cast shadows (a 1024 shadow map; about half the frame rate)");
  cmd->add_flag("--verify", args.verify,
                "Simulate the episode again from its scenario and seed and compare every recorded state");
  cmd->add_option("--scenario", args.scenario, "The scenario file (default: the path recorded)");
  cmd->add_flag("--force", args.force, "Go on when the scenario or the model differs from the recorded one");
  return cmd;
}

}  // namespace graspsim::cli
