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
#include "runner/perceived_world.h"
#include "sim/scene.h"
#include "sim/seeds.h"
#include "tools/cli_support.h"

namespace graspsim::runner {
namespace {

namespace fs = std::filesystem;
using perception::Cylinder;
using perception::GraspCandidate;

constexpr int kExitRan = 0, kExitBadInput = 2;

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
