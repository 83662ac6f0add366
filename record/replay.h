// Pictures of a recorded episode, re-rendered from its states without simulating: a video with
// an overlay (stage, sim time, grip width and force, the outcome at the end), a sheet of
// keyframes (each stage's start and the end), a plot of planned against executed joint angles
// and a CSV of the joint states.
#pragma once

#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <vector>

#include "record/recording.h"
#include "scenario/scenario.h"
#include "sim/camera.h"

namespace graspsim::record {

struct ReplayOptions {
  std::string camera = "overview";  // a scene camera's name, or "overview": a free camera on the table
  int width = 640, height = 480;
  double fps = 30.0;
  // The shadow map's side; 0: no shadows. A CPU renders frames twice as fast without
  // (bench/RESULTS.md), so shadows are asked for (replay --shadows).
  int shadow_size = 0;
};

// A stage as it ran, from the recording's events.
struct StageSpan {
  std::string name;
  double t0 = 0.0, t1 = 0.0;
  bool ok = true;
  std::string comment;
};
std::vector<StageSpan> stageSpans(const Recording& rec);

class Replay {
 public:
  // Rebuilds the recorded scene from `scenario` and the recording's seed. Throws
  // std::invalid_argument for a camera the scene does not have (naming the ones it has).
  Replay(const Recording& rec, const scenario::Scenario& scenario, ReplayOptions options);
  ~Replay();

  // SHA-256 of the model rebuilt here, to compare with the recording's model_sha256.
  std::string modelSha256() const;
  // Video frames at the options' fps over the recorded sim time, then one second on the end.
  std::size_t frameCount() const;
  cv::Mat frame(std::size_t i);  // BGR, width x height, with the overlay
  // The state of recorded step `index`, with the overlay; `final` adds the outcome banner.
  cv::Mat render(std::size_t index, bool final);

  // Encodes every frame: H.264 in .mp4, VP9 in .webm (OpenCV's FFmpeg backend). Returns the
  // frames written; throws std::runtime_error naming the file when it cannot be encoded.
  std::size_t writeVideo(const std::string& file);
  // One frame at each stage's start and one at the end (the failure, if any), tiled with labels.
  void writeKeyframes(const std::string& file);

 private:
  std::size_t indexAt(double t) const;  // the last recorded step at or before sim time t
  const Recording& rec_;
  ReplayOptions options_;
  std::shared_ptr<const sim::Scene> scene_;
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<sim::Renderer> renderer_;
  sim::ViewCamera view_;
  std::vector<StageSpan> spans_;
  std::string outcome_, outcome_message_;
  std::vector<uint8_t> rgb_;
};

// Joint angles against time for each arm joint: executed (recorded) against planned (the
// trajectory events), stage boundaries, and each trajectory's largest tracking error.
void writeMotionPlot(const Recording& rec, const std::string& file);
// One row per recorded step: step, t, qpos, qvel, ctrl (by name), pad contacts and forces, stage.
void writeJointCsv(const Recording& rec, const std::string& file);

}  // namespace graspsim::record
