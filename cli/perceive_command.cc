#include "cli/perceive_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "api/json_file.h"
#include "api/overlay.h"
#include "cli/errors.h"
#include "common/seeds.h"
#include "perception/pcd_io.h"
#include "perception/ply_io.h"
#include "perception/public_types.h"
#include "runner/look.h"
#include "runner/world_model.h"
#include "sim/scene.h"

namespace graspsim::cli {

using runner::GroundTruthError;

namespace {

namespace fs = std::filesystem;
using perception::GraspCandidate;

constexpr int kExitRan = kExitSuccess;

// ---- the perceive run ---------------------------------------------------------------------

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

nlohmann::json vec(const Eigen::Vector3f& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json detectionJson(const perception::Detection& d) {
  nlohmann::json j = {{"shape", perception::toString(d.shape)}, {"model", d.model},
                      {"center", vec(d.center())},              {"inliers", d.inliers().size()},
                      {"explained", d.explained},               {"confidence", d.confidence()}};
  if (d.shape == perception::Shape::kCylinder) {
    j["axis"] = vec(d.cylinder.axis);
    j["radius"] = d.cylinder.radius;
    j["height"] = d.cylinder.height;
  } else {
    j["axes"] = {vec(d.box.axes.col(0)), vec(d.box.axes.col(1)), vec(d.box.axes.col(2))};
    j["size"] = vec(d.box.size);
    j["faces_seen"] = {{"sides", d.box.side_faces}, {"top", d.box.top_face}};
  }
  return j;
}

nlohmann::json graspJson(const GraspCandidate& g) {
  return {{"kind", g.kind == GraspCandidate::Kind::kSide ? "side" : "top"},
          {"position", vec(g.position)},
          {"quaternion", g.quaternionWxyz()},
          {"approach", vec(g.approach())},
          {"width", g.width},
          {"score", g.score},
          {"object", g.object}};
}

nlohmann::json timingsJson(const perception::PipelineTimings& t, std::optional<double> render_ms) {
  nlohmann::json j = {{"crop", t.crop},       {"normals", t.normals}, {"plane", t.plane}, {"clusters", t.clusters},
                      {"objects", t.objects}, {"grasps", t.grasps},   {"total", t.total}};
  if (render_ms) j["render"] = *render_ms;  // not part of total
  return j;
}

// ---- command ------------------------------------------------------------------------------

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
  return ext;
}

void printSummary(const PerceiveRun& run, const fs::path& json_file) {
  const std::vector<perception::Detection>& detections = run.result.detections;
  for (size_t c = 0; c < detections.size(); ++c) {
    const perception::Detection& d = detections[c];
    const Eigen::Vector3f& p = d.center();
    if (d.shape == perception::Shape::kCylinder) {
      const perception::Cylinder& y = d.cylinder;
      std::cout << fmt::format(
          "object {}: cylinder ({}), centre ({:.4f}, {:.4f}, {:.4f}) m, axis ({:.3f}, {:.3f}, {:.3f}), radius "
          "{:.2f} mm, height {:.1f} mm, {} inliers, confidence {:.2f}\n",
          c, d.model, p.x(), p.y(), p.z(), y.axis.x(), y.axis.y(), y.axis.z(), y.radius * 1000, y.height * 1000,
          y.inliers.size(), y.confidence);
    } else {
      const perception::Box& b = d.box;
      std::cout << fmt::format(
          "object {}: box ({}), centre ({:.4f}, {:.4f}, {:.4f}) m, x axis ({:.3f}, {:.3f}, {:.3f}), size {:.1f} x "
          "{:.1f} x {:.1f} mm, {} inliers, confidence {:.2f}\n",
          c, d.model, p.x(), p.y(), p.z(), b.axes(0, 0), b.axes(1, 0), b.axes(2, 0), b.size.x() * 1000,
          b.size.y() * 1000, b.size.z() * 1000, b.inliers.size(), b.confidence);
    }
  }
  for (const GroundTruthError& e : run.gt_errors) {
    if (!e.detected) {
      std::cout << fmt::format("object {}: not detected\n", e.object);
      continue;
    }
    if (!e.shape_ok) {
      std::cout << fmt::format("truth {}: detection {} has the wrong shape, centre {:.2f} mm off\n", e.object,
                               e.detection, e.center_err_m * 1000);
    } else if (e.compared_as == scenario::ShapeKind::kCylinder) {
      std::cout << fmt::format("truth {}: object {}, radius error {:+.2f} mm, axis {:.2f} deg, centre {:.2f} mm\n",
                               e.object, e.detection, e.radius_err_m * 1000, e.axis_err_deg, e.center_err_m * 1000);
    } else {
      std::cout << fmt::format("truth {}: object {}, size error {:.2f} mm, axes {:.2f} deg, centre {:.2f} mm\n",
                               e.object, e.detection, e.size_err_m * 1000, e.axis_err_deg, e.center_err_m * 1000);
    }
  }
  std::cout << fmt::format("{}: {} objects, {} grasps, pipeline {:.1f} ms -> {}\n", run.input, detections.size(),
                           run.result.grasps.candidates.size(), run.result.timings.total, json_file.string());
}

// Loads and runs the input; nullopt after printing why for bad input.
std::optional<PerceiveRun> runInput(const PerceiveArgs& args) {
  const std::string ext = lowerExtension(args.input);
  if (ext == ".pcd" || ext == ".ply") {
    perception::PointCloud cloud;
    try {
      cloud = ext == ".pcd" ? perception::readPcd(args.input) : perception::readPly(args.input);
    } catch (const perception::CloudIoError& e) {
      std::cerr << e.what() << "\n";
      return std::nullopt;
    }
    return perceiveCloud(std::move(cloud), args.input, args.seed.value_or(1));
  }
  if (ext == ".yaml" || ext == ".yml") {
    const std::optional<scenario::Scenario> loaded = loadScenarioOrReport(args.input);
    if (!loaded) return std::nullopt;
    const scenario::Scenario& scenario = *loaded;
    if (reportPerceptionErrors(scenario)) return std::nullopt;
    std::optional<PerceiveRun> result;
    reportRunErrors([&] { result = perceiveScenario(scenario, args.seed.value_or(scenario.seed)); });
    return result;
  }
  std::cerr << fmt::format("{}: error: unknown input type '{}'; expected .pcd, .ply or a scenario .yaml\n", args.input,
                           ext);
  return std::nullopt;
}

}  // namespace

PerceiveRun perceiveCloud(perception::PointCloud cloud, const std::string& input, uint64_t seed) {
  PerceiveRun run;
  run.input = input;
  run.seed = seed;
  run.cloud = std::move(cloud);
  std::mt19937_64 rng(common::deriveSeed(seed, common::SeedStream::kPerception, 0));
  run.result = perception::runPipeline(run.cloud, run.options, rng);
  return run;
}

PerceiveRun perceiveScenario(const scenario::Scenario& scenario, uint64_t seed) {
  if (scenario.cameras.empty()) {
    throw std::invalid_argument(scenario.file + ": error: perceive needs a camera; the scenario has none");
  }
  runner::EpisodeExtensions extensions(scenario);
  PerceiveRun run;
  run.input = scenario.file;
  run.seed = seed;
  const scenario::SceneInstance instance = scenario::sample(scenario, seed);
  const auto scene = sim::Scene::compile(instance);
  const sim::World world(scene);
  const auto start = std::chrono::steady_clock::now();
  sim::Renderer renderer(scene);
  std::mt19937_64 noise_rng(common::deriveSeed(seed, common::SeedStream::kCameraNoise, 0));
  run.frame = renderer.capture(world, 0, &noise_rng);
  const std::vector<sim::RgbdFrame> frames = runner::lookFrames(renderer, world, scenario, *run.frame, seed, 0, true);
  run.render_ms = msSince(start);
  // The episode's first look, then the generator's candidates on every detection (the best 24 of
  // each, as the planner would be handed them).
  const auto look_start = std::chrono::steady_clock::now();
  runner::Look first = runner::look(frames, scenario, seed, 0, extensions);
  const double look_ms = msSince(look_start);
  const auto grasps_start = std::chrono::steady_clock::now();
  const std::vector<scenario::ObjectInstance> objects =
      runner::perceivedObjects(first.cloud, first.seen, scenario.table.height);
  run.result = std::move(first.seen);
  run.result.timings.objects = look_ms;
  const uint64_t grasp_seed = common::deriveSeed(seed, common::SeedStream::kGraspGenerator, 0);
  for (std::size_t d = 0; d < first.found.objects.size(); ++d) {
    std::vector<std::string> notes;
    const runner::GraspQuery query{first, static_cast<int>(d), objects, scenario::basePose(scenario.robot), grasp_seed};
    for (const planner::stages::GraspOption& g : runner::graspsFor(extensions, query, notes))
      run.result.grasps.candidates.push_back(runner::asCandidate(g, static_cast<int>(d)));
    for (std::string& n : notes) run.result.grasps.rejections.push_back(std::move(n));
  }
  perception::sortCandidates(run.result.grasps);
  run.result.timings.grasps = msSince(grasps_start);
  run.result.timings.total = msSince(look_start);
  run.options = perception::worldFrameOptions(first.table, frames.front().X_WC);
  run.cloud = std::move(first.cloud);
  run.gt_errors = runner::groundTruthErrors(instance, run.result.detections);
  return run;
}

nlohmann::json toJson(const PerceiveRun& run) {
  nlohmann::json j;
  j["input"] = run.input;
  j["seed"] = run.seed;
  j["frame"] = run.frame ? "world" : "camera";
  j["detections"] = nlohmann::json::array();
  for (const perception::Detection& d : run.result.detections) j["detections"].push_back(detectionJson(d));
  j["grasps"] = nlohmann::json::array();
  for (const GraspCandidate& g : run.result.grasps.candidates) j["grasps"].push_back(graspJson(g));
  j["notes"] = run.result.notes;
  j["timings_ms"] = timingsJson(run.result.timings, run.render_ms);
  if (run.frame) {
    j["gt_errors"] = nlohmann::json::array();
    for (const GroundTruthError& e : run.gt_errors) j["gt_errors"].push_back(runner::gtErrorJson(e));
  }
  return j;
}


void writeOverlayPng(const PerceiveRun& run, const std::string& path, int max_grasps) {
  if (!run.frame) throw std::invalid_argument("writeOverlayPng: the run has no rendered image");
  api::writeImage(api::overlayImage(*run.frame, &run.result, max_grasps), path);
}

int perceiveCommand(const PerceiveArgs& args) {
  std::optional<PerceiveRun> run;
  try {
    run = runInput(args);
  } catch (const runner::PluginFailure& e) {  // not bad input: the plugin's code failed
    std::cerr << "graspsim perceive: error: " << e.what() << "\n";
    return kExitFailed;
  }
  if (!run) return kExitBadInput;
  const fs::path dir(args.out);
  fs::create_directories(dir);
  api::writeJson(toJson(*run), dir / "perception.json");
  if (run->frame) writeOverlayPng(*run, (dir / "overlay.png").string());
  printSummary(*run, dir / "perception.json");
  return kExitRan;
}

CLI::App* addPerceiveCommand(CLI::App& app, PerceiveArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "perceive",
      "Find objects (cylinders, boxes) and grasps in a point cloud or in a scenario's rendered camera.\n"
      "INPUT is a .pcd/.ply cloud in the camera frame, or a scenario .yaml whose first\n"
      "camera renders the sampled scene (world frame, scored against the true objects).\n"
      "Writes DIR/perception.json, and DIR/overlay.png for a scenario.\n"
      "Exit code: 0 it ran (even if nothing was found), 1 a plugin's detector or grasp generator\n"
      "failed, 2 bad input or usage.");
  cmd->add_option("input", args.input, "Cloud (.pcd, .ply) or scenario (.yaml) file")->required();
  cmd->add_option("--seed", args.seed,
                  "Seed of the scene sample, camera noise and RANSAC (default: the scenario's "
                  "'seed', 1 for a cloud)");
  cmd->add_option("--out", args.out, "Output directory (created if missing)")->capture_default_str();
  return cmd;
}

}  // namespace graspsim::cli
