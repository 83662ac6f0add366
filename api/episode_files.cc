#include "api/episode_files.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "api/json_file.h"
#include "api/overlay.h"
#include "perception/cloud.h"
#include "perception/ply_io.h"
#include "record/recorder.h"
#include "runner/run_episode.h"

namespace graspsim::api {

namespace fs = std::filesystem;

void writeFrame(const sim::RgbdFrame& f, const perception::PerceptionResult* seen, const fs::path& dir) {
  const int W = f.intrinsics.width, H = f.intrinsics.height;
  cv::Mat rgb(H, W, CV_8UC3, const_cast<uint8_t*>(f.rgb.data())), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::Mat depth_mm(H, W, CV_16UC1);
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const double z = f.depth[static_cast<size_t>(v) * W + u] * 1000.0;
      depth_mm.at<uint16_t>(v, u) = static_cast<uint16_t>(std::clamp(std::lround(z), 0L, 65535L));
    }
  }
  writeImage(bgr, (dir / "rgb.png").string());
  writeImage(depth_mm, (dir / "depth.png").string());
  const cv::Mat overlay = overlayImage(f, seen);
  writeImage(overlay, (dir / "overlay.png").string());
  writeThumbnail(overlay, (dir / "thumb.jpg").string());
  perception::writePly((dir / "cloud.ply").string(),
                       perception::cloudFromDepth(f.depth.data(), f.rgb.data(), f.intrinsics, f.X_WC));
}

std::string resultJsonText(const runner::EpisodeResult& result) { return jsonText(runner::toJson(result)); }

runner::EpisodeResult runEpisodeInto(const scenario::Scenario& scenario, uint64_t seed, runner::WorldSource world,
                                     const EpisodeFiles& files, std::vector<std::string>& warnings) {
  fs::create_directories(files.dir);
  std::optional<record::FileSink> sink;
  std::optional<record::Recorder> recorder;
  if (files.record_every > 0) {
    sink.emplace((files.dir / "recording").string());
    recorder.emplace(*sink, scenario, seed, world, record::RecorderOptions{.stride = files.record_every});
  }
  runner::EpisodeResult result = runner::runEpisode(
      scenario, seed,
      {.capture = files.images != Which::kNone, .world = world, .observer = recorder ? &*recorder : nullptr});
  if (sink) {
    try {
      sink->close();
    } catch (const std::runtime_error& e) {
      warnings.push_back(std::string(e.what()) + " (the recording is incomplete; the episode's result stands)");
    }
  }
  writeJson(runner::toJson(result), files.dir / "result.json");
  if (result.has_frame && (files.images == Which::kAll || (files.images == Which::kFailures && !result.success()))) {
    writeFrame(result.frame, result.first_seen ? &*result.first_seen : nullptr, files.dir);
  }
  return result;
}

}  // namespace graspsim::api
