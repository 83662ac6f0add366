// One look at the scene: the frames a look takes, their clouds in the world frame without the
// robot's own points, and what the perception pipeline finds in them.
#pragma once

#include <cstdint>
#include <vector>

#include "perception/cloud.h"
#include "perception/pipeline.h"
#include "scenario/scenario.h"
#include "sim/camera.h"
#include "sim/scene.h"

namespace graspsim::runner {

// The organized, coloured cloud of a frame, in the world frame.
perception::PointCloud cloudOf(const sim::RgbdFrame& frame);

// Pipeline options for a cloud in the world frame seen from X_WC: the camera position as the
// viewpoint, the working volume over the table's x/y extent from 5 cm below its top to 50 cm
// above (robot links inside it stand on nothing and are dropped by the pipeline's upright_only).
perception::PipelineOptions worldFrameOptions(const scenario::TableSpec& table, const Eigen::Isometry3d& X_WC);

// One look at the scene: a frame's cloud without the robot's own points (at the world's joint
// state) and what the pipeline found in it, with RANSAC seeded for look number `look` of the
// episode seeded with `seed` (common/seeds.h).
struct Look {
  perception::PointCloud cloud;  // world frame; robot points are NaN
  perception::PipelineOptions options;
  perception::PerceptionResult seen;
  int robot_points_removed = 0;
  int cameras = 1;  // frames fused
};
Look look(const sim::RgbdFrame& frame, const scenario::TableSpec& table, uint64_t seed, int look);

// One look through several cameras (frames of the same instant, the first camera's first):
// each frame's cloud without its robot pixels, its normals estimated in its own image and
// oriented toward its camera, then one unorganized cloud in the world frame, whose first
// points are the first frame's pixels in image order. One frame is look(frame).
Look look(const std::vector<sim::RgbdFrame>& frames, const scenario::TableSpec& table, uint64_t seed, int look);

// The frames a look takes: `first` (the first camera's capture number `capture`), and when the
// scenario fuses its cameras (perception.fuse_cameras), a capture of every other camera, its
// noise (when `noise`) drawn from the capture's seed derived again with the camera index.
std::vector<sim::RgbdFrame> lookFrames(sim::Renderer& renderer, const sim::World& world,
                                       const scenario::Scenario& scenario, sim::RgbdFrame first, uint64_t seed,
                                       int capture, bool noise);

}  // namespace graspsim::runner
