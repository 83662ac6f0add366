// `graspsim run SCENARIO`: one episode, judged, into a directory (result.json and the first
// capture's images); and runInto, the same episode as `graspsim worker` runs it for a batch.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "api/episode_files.h"
#include "runner/episode.h"
#include "scenario/scenario.h"

namespace graspsim::cli {

struct RunArgs {
  std::string scenario;
  std::optional<uint64_t> seed;
  std::string out = "out/run";
  bool oracle = false;
  bool explain = false;
  bool record = false;
  int record_every = 1;
};

CLI::App* addRunCommand(CLI::App& app, RunArgs& args);

// Exit code: 0 success, 1 the episode failed, 2 bad input.
int runCommand(const RunArgs& args);

using api::Which;

// Runs one episode and writes DIR/result.json and the images; nullopt, with the reason on stderr,
// for input the scenario's validation could not catch (a scene that cannot be sampled) and for
// results that cannot be written (a full disk).
// With record_every > 0 it also records the episode into DIR/recording, every record_every-th
// control step.
std::optional<runner::EpisodeResult> runInto(const scenario::Scenario& scenario, uint64_t seed,
                                             runner::WorldSource world, const std::filesystem::path& dir, Which images,
                                             int record_every = 0);

}  // namespace graspsim::cli
