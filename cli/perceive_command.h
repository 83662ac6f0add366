// graspsim perceive: the perception pipeline on a point-cloud file (a real sensor's cloud, in
// the camera frame) or on a scenario's rendered first camera (world frame), scored against the
// ground truth when there is one (runner/perceived_world.h does the work).
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "runner/perceived_world.h"

namespace graspsim::cli {

// The rendered image with each cylinder's inliers tinted, its axis drawn, and the best
// `max_grasps` grasps (TCP, closing direction and approach). Needs run.frame.
void writeOverlayPng(const runner::PerceiveRun& run, const std::string& path, int max_grasps = 5);

struct PerceiveArgs {
  std::string input;  // .pcd, .ply or scenario .yaml
  std::string out = "out/perceive";
  std::optional<uint64_t> seed;  // default: the scenario's seed; 1 for a cloud file
};

// The `graspsim perceive` command: runs, prints one line per cylinder, writes DIR/perception.json
// (and DIR/overlay.png for a scenario). Returns the exit code: 0 when it ran, even if nothing was
// found; 2 for bad input, with the reason on stderr.
CLI::App* addPerceiveCommand(CLI::App& app, PerceiveArgs& args);

int perceiveCommand(const PerceiveArgs& args);

}  // namespace graspsim::cli
