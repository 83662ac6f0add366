// An episode and its files, as `graspsim run --out DIR`, `graspsim worker` and the public
// runEpisode write them: DIR/result.json, the first capture's images and cloud, and a recording.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "perception/pipeline.h"
#include "runner/episode.h"
#include "scenario/scenario.h"
#include "sim/camera.h"

namespace graspsim::api {

enum class Which { kAll, kFailures, kNone };  // which episodes keep their images, or a recording

struct EpisodeFiles {
  std::filesystem::path dir;
  Which images = Which::kAll;
  int record_every = 0;  // > 0: DIR/recording, every record_every-th control step
};

// Runs one episode into `files.dir` (created if missing). Throws what runner::runEpisode throws
// (bad input only running finds), and std::runtime_error naming a file it cannot write. A
// recording that cannot be finished is a warning (appended to `warnings`): the result stands.
runner::EpisodeResult runEpisodeInto(const scenario::Scenario& scenario, uint64_t seed, runner::WorldSource world,
                                     const EpisodeFiles& files, std::vector<std::string>& warnings);

// Writes rgb.png, depth.png (16-bit, millimetres, 0 = no return), cloud.ply (world frame), and
// overlay.png with perception's findings (`seen`, may be null) and its thumbnail thumb.jpg.
void writeFrame(const sim::RgbdFrame& frame, const perception::PerceptionResult* seen, const std::filesystem::path& dir);

// result.json's text: indented, with a final newline.
std::string resultJsonText(const runner::EpisodeResult& result);

}  // namespace graspsim::api
