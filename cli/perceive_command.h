// graspsim perceive: the perception pipeline on a point-cloud file (a real sensor's cloud, in
// the camera frame) or on a scenario's rendered first camera (world frame: the episode's first
// look, runner/look.h), scored against the ground truth when there is one
// (runner/perception_score.h).
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "perception/cloud.h"
#include "perception/pipeline.h"
#include "runner/perception_score.h"
#include "scenario/scenario.h"
#include "sim/camera.h"

namespace graspsim::cli {

struct PerceiveRun {
  std::string input;  // file the cloud or the scenario came from
  uint64_t seed = 0;  // of the sample, the camera noise and the pipeline's RANSAC
  perception::PointCloud cloud;
  perception::PipelineOptions options;  // what the pipeline ran with
  perception::PerceptionResult result;
  std::optional<sim::RgbdFrame> frame;      // scenario input: the rendered image
  std::optional<double> render_ms;          // scenario input: rendering
  std::vector<runner::GroundTruthError> gt_errors;  // scenario input: one per true object
};

// Runs the pipeline on a sensor cloud in the camera frame (viewpoint at the origin, default
// working volume z in [0, 1.5] m).
PerceiveRun perceiveCloud(perception::PointCloud cloud, const std::string& input, uint64_t seed);

// Samples the scenario with `seed`, renders its first camera (with its noise model, noise drawn
// from the seed), takes the episode's first look at it (self filter, pipeline in the world
// frame) and scores it against the true objects.
// Throws scenario::SampleError / sim::SceneError as the episode runner does, std::invalid_argument
// when the scenario has no camera.
PerceiveRun perceiveScenario(const scenario::Scenario& scenario, uint64_t seed);

// perception.json content: detections, grasps (best first), notes, timings_ms, and gt_errors
// for a scenario.
nlohmann::json toJson(const PerceiveRun& run);

// The rendered image with each cylinder's inliers tinted, its axis drawn, and the best
// `max_grasps` grasps (TCP, closing direction and approach). Needs run.frame.
void writeOverlayPng(const PerceiveRun& run, const std::string& path, int max_grasps = 5);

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
