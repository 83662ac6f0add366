// graspsim replay: what a recorded episode did (`graspsim run --record`), without simulating:
// a video, keyframes, a motion plot and a CSV re-rendered from the recorded states; or, with
// --verify, the episode simulated again and compared with the recording bit for bit.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace graspsim::cli {

struct ReplayArgs {
  std::string dir;  // an episode directory holding `recording`, or the recording file
  std::string scenario;  // default: the path the recording names
  std::string video, frames, plot, csv;
  std::string camera = "overview";
  std::string size = "640x480";
  double fps = 30.0;
  bool shadows = false;
  bool verify = false;
  bool force = false;  // replay even when the scenario or the model differs from the recorded ones
};

// Returns the exit code: 0 done (verify: identical), 1 verify found a difference, 2 bad input
// (an unreadable or corrupt recording, hashes that differ without --force, bad options).
CLI::App* addReplayCommand(CLI::App& app, ReplayArgs& args);

int replayCommand(const ReplayArgs& args);

}  // namespace graspsim::cli
