#include "cli/run_command.h"

#include <fmt/format.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "api/episode_files.h"
#include "cli/errors.h"

namespace graspsim::cli {
namespace {

namespace fs = std::filesystem;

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
  runner::EpisodeResult result;
  std::vector<std::string> warnings;
  try {
    const bool ran = reportRunErrors(
        [&] { result = api::runEpisodeInto(scenario, seed, world, {dir, images, record_every}, warnings); });
    if (!ran) return std::nullopt;
  } catch (const std::runtime_error& e) {  // a full disk or an unwritable --out
    std::cerr << "error: " << e.what() << ": the episode's results are incomplete\n";
    return std::nullopt;
  }
  for (const std::string& note : result.model_notes) std::cerr << note << "\n";
  for (const std::string& warning : warnings) std::cerr << warning << "\n";
  return result;
}

int runCommand(const RunArgs& args) {
  const std::optional<scenario::Scenario> loaded = loadScenarioOrReport(args.scenario);
  if (!loaded) return kExitBadInput;
  const scenario::Scenario& scenario = *loaded;
  if (!args.oracle && reportPerceptionErrors(scenario)) return kExitBadInput;
  for (const std::string& warning : payloadWarningsOf(scenario)) std::cerr << warning << "\n";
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
