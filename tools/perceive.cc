#include "tools/perceive.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "perception/pcd_io.h"
#include "perception/ply_io.h"
#include "sim/scene.h"
#include "tools/cli_support.h"
#include "tools/episode.h"

namespace graspsim::runner {
namespace {

namespace fs = std::filesystem;
using perception::Cylinder;
using perception::GraspCandidate;

constexpr int kExitRan = 0, kExitBadInput = 2;

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))) * 180.0 / M_PI;
}


GroundTruthError errorOf(const sim::ObjectInstance& truth, const std::vector<Cylinder>& cylinders) {
  GroundTruthError e;
  e.object = truth.name;
  const Eigen::Vector3d true_center = truth.X_WO.translation();
  double nearest = INFINITY;
  for (size_t c = 0; c < cylinders.size(); ++c) {
    const double distance = (cylinders[c].center.cast<double>() - true_center).norm();
    if (distance < nearest) {
      nearest = distance;
      e.cylinder = int(c);
    }
  }
  // A nearest detection whose centre is outside the true body belongs to something else.
  e.detected = nearest < truth.radius;
  if (!e.detected) {
    e.cylinder = -1;
    return e;
  }
  const Cylinder& found = cylinders[size_t(e.cylinder)];
  e.radius_err_m = found.radius - truth.radius;
  e.axis_err_deg = angleDeg(found.axis.cast<double>(), truth.X_WO.linear().col(2));
  e.center_err_m = nearest;
  return e;
}

nlohmann::json vec(const Eigen::Vector3f& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json cylinderJson(const Cylinder& c) {
  return {{"center", vec(c.center)}, {"axis", vec(c.axis)},         {"radius", c.radius},
          {"height", c.height},      {"inliers", c.inliers.size()}, {"confidence", c.confidence}};
}

nlohmann::json graspJson(const GraspCandidate& g) {
  return {{"kind", g.kind == GraspCandidate::Kind::kSide ? "side" : "top"},
          {"position", vec(g.position)},
          {"quaternion", g.quaternionWxyz()},
          {"approach", vec(g.approach())},
          {"width", g.width},
          {"score", g.score},
          {"object", g.cylinder}};
}

nlohmann::json timingsJson(const perception::PipelineTimings& t, std::optional<double> render_ms) {
  nlohmann::json j = {{"crop", t.crop},           {"normals", t.normals}, {"plane", t.plane}, {"clusters", t.clusters},
                      {"cylinders", t.cylinders}, {"grasps", t.grasps},   {"total", t.total}};
  if (render_ms) j["render"] = *render_ms;  // not part of total
  return j;
}

}  // namespace

nlohmann::json gtErrorJson(const GroundTruthError& e) {
  nlohmann::json j = {{"object", e.object}, {"detected", e.detected}};
  if (!e.detected) return j;
  j["cylinder"] = e.cylinder;
  j["radius_err_m"] = e.radius_err_m;
  j["axis_err_deg"] = e.axis_err_deg;
  j["center_err_m"] = e.center_err_m;
  return j;
}

namespace {

// ---- overlay ------------------------------------------------------------------------------

const std::array<cv::Scalar, 6> kPalette = {cv::Scalar(0, 255, 255), cv::Scalar(255, 0, 255), cv::Scalar(255, 255, 0),
                                            cv::Scalar(0, 165, 255), cv::Scalar(0, 255, 0),   cv::Scalar(255, 128, 0)};

// Pixel of a world point seen by the frame's camera; nullopt behind the camera.
std::optional<cv::Point> project(const sim::RgbdFrame& f, const Eigen::Vector3f& p_W) {
  const Eigen::Vector3d p_C = f.X_WC.inverse() * p_W.cast<double>();
  if (p_C.z() <= 1e-6) return std::nullopt;
  const sim::PinholeIntrinsics& k = f.intrinsics;
  return cv::Point(int(std::lround(k.fx * p_C.x() / p_C.z() + k.cx)),
                   int(std::lround(k.fy * p_C.y() / p_C.z() + k.cy)));
}

void drawSegment(cv::Mat& image, const sim::RgbdFrame& f, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                 const cv::Scalar& color, int thickness) {
  const std::optional<cv::Point> pa = project(f, a), pb = project(f, b);
  if (pa && pb) cv::line(image, *pa, *pb, color, thickness, cv::LINE_AA);
}

// Inliers are cloud indices of the organized cloud, i.e. pixel indices.
void tintInliers(cv::Mat& image, const Cylinder& c, const cv::Scalar& color) {
  for (int i : c.inliers) {
    cv::Vec3b& px = image.at<cv::Vec3b>(i / image.cols, i % image.cols);
    for (int ch = 0; ch < 3; ++ch) px[ch] = cv::saturate_cast<uint8_t>(0.4 * px[ch] + 0.6 * color[ch]);
  }
}

// TCP dot, the finger opening across the closing direction and a 5 cm approach stub.
void drawGrasp(cv::Mat& image, const sim::RgbdFrame& f, const GraspCandidate& g, const cv::Scalar& color) {
  const Eigen::Vector3f half_opening = 0.5f * g.width * g.closing();
  drawSegment(image, f, g.position - half_opening, g.position + half_opening, color, 2);
  drawSegment(image, f, g.position - 0.05f * g.approach(), g.position, cv::Scalar(255, 255, 255), 1);
  if (const std::optional<cv::Point> p = project(f, g.position)) cv::circle(image, *p, 3, color, cv::FILLED);
}

// ---- command ------------------------------------------------------------------------------

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
  return ext;
}

void writeJson(const nlohmann::json& j, const fs::path& file) {
  std::ofstream out(file);
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

void printSummary(const PerceiveRun& run, const fs::path& json_file) {
  const std::vector<Cylinder>& cylinders = run.result.cylinders;
  for (size_t c = 0; c < cylinders.size(); ++c) {
    const Cylinder& y = cylinders[c];
    std::cout << fmt::format(
        "cylinder {}: centre ({:.4f}, {:.4f}, {:.4f}) m, axis ({:.3f}, {:.3f}, {:.3f}), radius {:.2f} mm, "
        "height {:.1f} mm, {} inliers, confidence {:.2f}\n",
        c, y.center.x(), y.center.y(), y.center.z(), y.axis.x(), y.axis.y(), y.axis.z(), y.radius * 1000,
        y.height * 1000, y.inliers.size(), y.confidence);
  }
  for (const GroundTruthError& e : run.gt_errors) {
    if (!e.detected) {
      std::cout << fmt::format("object {}: not detected\n", e.object);
      continue;
    }
    std::cout << fmt::format("object {}: cylinder {}, radius error {:+.2f} mm, axis {:.2f} deg, centre {:.2f} mm\n",
                             e.object, e.cylinder, e.radius_err_m * 1000, e.axis_err_deg, e.center_err_m * 1000);
  }
  std::cout << fmt::format("{}: {} cylinders, {} grasps, pipeline {:.1f} ms -> {}\n", run.input, cylinders.size(),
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
    const std::optional<sim::Scenario> loaded = loadScenarioOrReport(args.input);
    if (!loaded) return std::nullopt;
    const sim::Scenario& scenario = *loaded;
    try {
      return perceiveScenario(scenario, args.seed.value_or(scenario.seed));
    } catch (const sim::SampleError& e) {
      std::cerr << e.what() << "\n";
    } catch (const sim::SceneError& e) {
      std::cerr << e.what() << "\n";
    } catch (const std::invalid_argument& e) {
      std::cerr << e.what() << "\n";
    }
    return std::nullopt;
  }
  std::cerr << fmt::format("{}: error: unknown input type '{}'; expected .pcd, .ply or a scenario .yaml\n", args.input,
                           ext);
  return std::nullopt;
}

}  // namespace

perception::PointCloud cloudOf(const sim::RgbdFrame& f) {
  const sim::PinholeIntrinsics& k = f.intrinsics;
  const perception::Intrinsics K{k.width, k.height, k.fx, k.fy, k.cx, k.cy};
  return perception::cloudFromDepth(f.depth.data(), f.rgb.data(), K, f.X_WC);
}

perception::PipelineOptions worldFrameOptions(const sim::TableSpec& table, const Eigen::Isometry3d& X_WC) {
  perception::PipelineOptions options;
  options.viewpoint = X_WC.translation().cast<float>();
  const Eigen::Vector2d half_size(0.5 * table.size[0], 0.5 * table.size[1]);
  const Eigen::Vector2d lo = Eigen::Vector2d(table.center_xy[0], table.center_xy[1]) - half_size;
  const Eigen::Vector2d hi = Eigen::Vector2d(table.center_xy[0], table.center_xy[1]) + half_size;
  options.crop = Eigen::AlignedBox3f(Eigen::Vector3f(float(lo.x()), float(lo.y()), float(table.height - 0.05)),
                                     Eigen::Vector3f(float(hi.x()), float(hi.y()), float(table.height + 0.5)));
  return options;
}

PerceiveRun perceiveCloud(perception::PointCloud cloud, const std::string& input, uint64_t seed) {
  PerceiveRun run;
  run.input = input;
  run.seed = seed;
  run.cloud = std::move(cloud);
  std::mt19937_64 rng(seed);
  run.result = perception::runPipeline(run.cloud, run.options, rng);
  return run;
}

PerceiveRun perceiveScenario(const sim::Scenario& scenario, uint64_t seed) {
  if (scenario.cameras.empty()) {
    throw std::invalid_argument(scenario.file + ": error: perceive needs a camera; the scenario has none");
  }
  PerceiveRun run;
  run.input = scenario.file;
  run.seed = seed;
  const sim::SceneInstance instance = sim::sample(scenario, seed);
  const auto scene = sim::Scene::compile(instance);
  const sim::World world(scene);
  const auto start = std::chrono::steady_clock::now();
  sim::Renderer renderer(scene);
  std::mt19937_64 noise_rng(cameraNoiseSeed(seed));
  run.frame = renderer.capture(world, 0, &noise_rng);
  run.cloud = cloudOf(*run.frame);
  run.render_ms = msSince(start);
  run.options = worldFrameOptions(scenario.table, run.frame->X_WC);
  std::mt19937_64 rng(seed);
  run.result = perception::runPipeline(run.cloud, run.options, rng);
  run.gt_errors = groundTruthErrors(instance, run.result.cylinders);
  return run;
}

std::vector<GroundTruthError> groundTruthErrors(const sim::SceneInstance& instance,
                                                const std::vector<Cylinder>& cylinders) {
  std::vector<GroundTruthError> errors;
  for (const sim::ObjectInstance& object : instance.objects) {
    if (object.shape == sim::ShapeKind::kCylinder) errors.push_back(errorOf(object, cylinders));
  }
  return errors;
}

nlohmann::json toJson(const PerceiveRun& run) {
  nlohmann::json j;
  j["input"] = run.input;
  j["seed"] = run.seed;
  j["frame"] = run.frame ? "world" : "camera";
  j["cylinders"] = nlohmann::json::array();
  for (const Cylinder& c : run.result.cylinders) j["cylinders"].push_back(cylinderJson(c));
  j["grasps"] = nlohmann::json::array();
  for (const GraspCandidate& g : run.result.grasps.candidates) j["grasps"].push_back(graspJson(g));
  j["notes"] = run.result.notes;
  j["timings_ms"] = timingsJson(run.result.timings, run.render_ms);
  if (run.frame) {
    j["gt_errors"] = nlohmann::json::array();
    for (const GroundTruthError& e : run.gt_errors) j["gt_errors"].push_back(gtErrorJson(e));
  }
  return j;
}

void writeOverlayPng(const PerceiveRun& run, const std::string& path, int max_grasps) {
  if (!run.frame) throw std::invalid_argument("writeOverlayPng: the run has no rendered image");
  const sim::RgbdFrame& f = *run.frame;
  cv::Mat rgb(f.intrinsics.height, f.intrinsics.width, CV_8UC3, const_cast<uint8_t*>(f.rgb.data())), image;
  cv::cvtColor(rgb, image, cv::COLOR_RGB2BGR);
  const std::vector<Cylinder>& cylinders = run.result.cylinders;
  for (size_t c = 0; c < cylinders.size(); ++c) {
    const cv::Scalar& color = kPalette[c % kPalette.size()];
    tintInliers(image, cylinders[c], color);
    const Eigen::Vector3f half_axis = 0.5f * cylinders[c].height * cylinders[c].axis;
    drawSegment(image, f, cylinders[c].center - half_axis, cylinders[c].center + half_axis, color, 2);
  }
  const std::vector<GraspCandidate>& grasps = run.result.grasps.candidates;
  for (size_t g = 0; g < std::min(grasps.size(), size_t(std::max(0, max_grasps))); ++g) {
    drawGrasp(image, f, grasps[g], kPalette[size_t(grasps[g].cylinder) % kPalette.size()]);
  }
  if (!cv::imwrite(path, image)) throw std::runtime_error("cannot write " + path);
}

int perceiveCommand(const PerceiveArgs& args) {
  const std::optional<PerceiveRun> run = runInput(args);
  if (!run) return kExitBadInput;
  const fs::path dir(args.out);
  fs::create_directories(dir);
  writeJson(toJson(*run), dir / "perception.json");
  if (run->frame) writeOverlayPng(*run, (dir / "overlay.png").string());
  printSummary(*run, dir / "perception.json");
  return kExitRan;
}

}  // namespace graspsim::runner
