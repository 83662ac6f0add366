// One look at the scene: the frames a look takes, their cloud in the world frame without the
// robot's own points, and what the scenario's detector (the registry's; "ransac" by default)
// finds in it.
#pragma once

#include <cstdint>
#include <vector>

#include <graspsim/perception.h>

#include "perception/cloud.h"
#include "perception/pipeline.h"
#include "runner/extensions.h"
#include "scenario/scenario.h"
#include "sim/camera.h"
#include "sim/scene.h"

namespace graspsim::runner {

// The organized, coloured cloud of a frame, in the world frame.
perception::PointCloud cloudOf(const sim::RgbdFrame& frame);

TableView tableView(const scenario::TableSpec& table);
CameraView cameraView(const sim::RgbdFrame& frame, const std::string& name);

// A look: the cloud of its frames (the first camera's first) without their robot pixels, the
// normals of each frame estimated in its own image and oriented toward its camera, and the
// detector's findings. One frame gives its organized cloud; several one unorganized cloud whose
// first points are the first frame's pixels in image order.
struct Look {
  perception::PointCloud cloud;  // world frame; robot points are NaN
  std::vector<Eigen::Vector3f> normals;
  std::vector<CameraView> cameras;
  TableView table;
  Detections found;                   // the detector's, checked
  perception::PerceptionResult seen;  // `found` in perception's types (no grasps, no plane)
  int robot_points_removed = 0;
};

// The cloud and normals of the frames, without detections: what a detector is handed.
Look lookAt(const std::vector<sim::RgbdFrame>& frames, const scenario::Scenario& scenario);

// lookAt, then the detector, seeded for look number `look` of the episode seeded with `seed`
// (common/seeds.h: the built-in's RANSAC from kPerception). Throws PluginFailure.
Look look(const std::vector<sim::RgbdFrame>& frames, const scenario::Scenario& scenario, uint64_t seed, int look,
          EpisodeExtensions& extensions);

// The frames a look takes: `first` (the first camera's capture number `capture`), and when the
// scenario fuses its cameras (perception.fuse_cameras), a capture of every other camera, its
// noise (when `noise`) drawn from the capture's seed derived again with the camera index.
std::vector<sim::RgbdFrame> lookFrames(sim::Renderer& renderer, const sim::World& world,
                                       const scenario::Scenario& scenario, sim::RgbdFrame first, uint64_t seed,
                                       int capture, bool noise);

}  // namespace graspsim::runner
