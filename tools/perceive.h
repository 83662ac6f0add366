// graspsim perceive: the perception pipeline on a point-cloud file (a real sensor's cloud, in
// the camera frame) or on a scenario's rendered first camera (world frame), scored against the
// ground truth when there is one.
//
//   PerceiveRun r = perceiveScenario(loadScenario("scenarios/three_cylinders.yaml"), 1);
//   writePerceptionJson(r, "out/perceive/perception.json");
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "perception/cloud.h"
#include "perception/pipeline.h"
#include "sim/camera.h"
#include "sim/scenario.h"

namespace graspsim::runner {

// How well one true cylinder object was found: errors against the nearest detected cylinder.
struct GroundTruthError {
  std::string object;       // the scenario object's name
  bool detected = false;    // a detected centre lies within the true radius of the true centre
  int cylinder = -1;        // index of the matched detection, when detected
  double radius_err_m = 0;  // detected - true
  double axis_err_deg = 0;  // angle between the axes, sign ignored
  double center_err_m = 0;  // distance between the centres (middle of the height)
};

struct PerceiveRun {
  std::string input;  // file the cloud or the scenario came from
  uint64_t seed = 0;  // of the sample, the camera noise and the pipeline's RANSAC
  perception::PointCloud cloud;
  perception::PipelineOptions options;  // what the pipeline ran with
  perception::PerceptionResult result;
  std::optional<sim::RgbdFrame> frame;      // scenario input: the rendered image
  std::optional<double> render_ms;          // scenario input: rendering and cloud conversion
  std::vector<GroundTruthError> gt_errors;  // scenario input: one per true cylinder object
};

// The organized, coloured cloud of a frame, in the world frame.
perception::PointCloud cloudOf(const sim::RgbdFrame& frame);

// Pipeline options for a cloud in the world frame seen from X_WC: the camera position as the
// viewpoint, the working volume over the table's x/y extent from 5 cm below its top to 50 cm
// above (robot links inside it stand on nothing and are dropped by the pipeline's upright_only).
perception::PipelineOptions worldFrameOptions(const sim::TableSpec& table, const Eigen::Isometry3d& X_WC);

// Runs the pipeline on a sensor cloud in the camera frame (viewpoint at the origin, default
// working volume z in [0, 1.5] m).
PerceiveRun perceiveCloud(perception::PointCloud cloud, const std::string& input, uint64_t seed);

// Samples the scenario with `seed`, renders its first camera (with its noise model, noise drawn
// from the seed), runs the pipeline in the world frame and scores it against the true objects.
// Throws sim::SampleError / sim::SceneError as the episode runner does, std::invalid_argument
// when the scenario has no camera.
PerceiveRun perceiveScenario(const sim::Scenario& scenario, uint64_t seed);

// Each true cylinder of the instance matched to its nearest detected cylinder.
std::vector<GroundTruthError> groundTruthErrors(const sim::SceneInstance& instance,
                                                const std::vector<perception::Cylinder>& cylinders);

// One error as JSON: object, detected, and when detected the cylinder and the errors.
nlohmann::json gtErrorJson(const GroundTruthError& error);

// perception.json content: cylinders, grasps (best first), timings_ms, and gt_errors for a
// scenario.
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
int perceiveCommand(const PerceiveArgs& args);

}  // namespace graspsim::runner
