#include "cli/worker_command.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "batch/job_line.h"
#include "cli/errors.h"
#include "cli/run_command.h"
#include "extensions/plugins.h"
#include "record/replay.h"
#include "runner/episode.h"

namespace graspsim::cli {
namespace {

namespace fs = std::filesystem;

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

}  // namespace

// Started by `graspsim batch` only; not listed in --help.
CLI::App* addWorkerCommand(CLI::App& app, WorkerArgs& args) {
  CLI::App* cmd = app.add_subcommand("worker", "")->group("");
  cmd->add_option("--keep", args.keep)->check(CLI::IsMember({"all", "failures", "none"}));
  cmd->add_option("--record", args.record)->check(CLI::IsMember({"all", "failures", "none"}));
  cmd->add_flag("--oracle", args.oracle);
  return cmd;
}

// Each job line (batch/job_line.h) runs its episode into DIR, its stderr into DIR/stderr.txt, and
// is answered with one line on stdout; the scenarios are loaded once per worker.
int workerCommand(const WorkerArgs& args) {
  const runner::WorldSource world = args.oracle ? runner::WorldSource::kGroundTruth : runner::WorldSource::kPerception;
  const Which images = args.keep == "all" ? Which::kAll : args.keep == "none" ? Which::kNone : Which::kFailures;
  const Which recordings = args.record == "all" ? Which::kAll : args.record == "none" ? Which::kNone : Which::kFailures;
  std::map<std::string, scenario::Scenario> scenarios;  // loaded once per worker
  runner::keepFreedMemory();
  extensions::nameHungPluginOn(batch::kHungSignal);  // a hung episode's record names the plugin
  std::string line;
  while (std::getline(std::cin, line)) {
    const std::optional<batch::JobLine> job = batch::parseJobLine(line);
    if (!job) {
      std::cout << "error: malformed job line" << std::endl;
      continue;
    }
    const uint64_t seed = job->seed;
    const fs::path dir = job->dir;
    const std::string& file = job->scenario;
    fs::create_directories(dir);
    std::fflush(stderr);
    const int err = ::open((dir / "stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (err >= 0) {
      ::dup2(err, STDERR_FILENO);
      ::close(err);
    }
    auto it = scenarios.find(file);
    if (it == scenarios.end()) {
      std::optional<scenario::Scenario> loaded = loadScenarioOrReport(file);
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
    std::cout << (ok ? batch::kJobDone : "error: the episode could not run (its stderr says why)") << std::endl;
  }
  return kExitSuccess;
}

}  // namespace graspsim::cli
