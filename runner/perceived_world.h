// The world models an episode's planner is told, and perception scored against the truth, shared
// by `graspsim run` and `graspsim perceive`: the cloud of a frame, the robot's self filter, the
// pipeline, which detection is the target, the obstacles, the target's grasp options. The
// perceived world (perceivedWorld) carries nothing of the simulator's truth, which only scores
// it; the true world (trueWorld) is the oracle's, for comparison.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "perception/cloud.h"
#include "perception/pipeline.h"
#include "planner/stages/robot_stages.h"
#include "scenario/scenario.h"
#include "sim/camera.h"
#include "sim/scene.h"

namespace graspsim::runner {

// How well one true object was found: errors against the nearest detection.
struct GroundTruthError {
  std::string object;       // the scenario object's name
  scenario::ShapeKind shape = scenario::ShapeKind::kCylinder;  // the true shape
  // What the detection is compared with: the shape itself, or a mesh's primitive (primitiveOf):
  // a cylinder for a round mesh, else its bounding box.
  scenario::ShapeKind compared_as = scenario::ShapeKind::kCylinder;
  // The nearest detected centre lies within the true body's inscribed radius of the true centre
  // (a cylinder's radius, half a box's shorter side).
  bool detected = false;
  int detection = -1;       // index of the matched detection, when detected
  bool shape_ok = false;    // the detection has the true shape
  double radius_err_m = 0;  // cylinders detected as cylinders: detected - true
  // Boxes detected as boxes: the largest |detected - true| extent, axes matched by the yaw.
  double size_err_m = 0;
  // Cylinders: angle between the axes, sign ignored. Boxes: the angle between the nearest
  // axes (yaw error modulo 90 degrees, tilt included).
  double axis_err_deg = 0;
  // Distance between the centres (middle of the height); a mesh's only horizontally (a bottle's
  // body is lower than its bounds).
  double center_err_m = 0;
};

// A mesh object as the primitive its perception and the oracle are measured against (see
// scenario::ObjectMesh::round): an upright cylinder of the body radius about the mesh's z axis over
// its full height, or its bounding box; same pose, mass and friction. Other shapes are returned
// as they are.
scenario::ObjectInstance primitiveOf(const scenario::ObjectInstance& o);

struct PerceiveRun {
  std::string input;  // file the cloud or the scenario came from
  uint64_t seed = 0;  // of the sample, the camera noise and the pipeline's RANSAC
  perception::PointCloud cloud;
  perception::PipelineOptions options;  // what the pipeline ran with
  perception::PerceptionResult result;
  std::optional<sim::RgbdFrame> frame;      // scenario input: the rendered image
  std::optional<double> render_ms;          // scenario input: rendering
  std::vector<GroundTruthError> gt_errors;  // scenario input: one per true object
};

// The organized, coloured cloud of a frame, in the world frame.
perception::PointCloud cloudOf(const sim::RgbdFrame& frame);

// Pipeline options for a cloud in the world frame seen from X_WC: the camera position as the
// viewpoint, the working volume over the table's x/y extent from 5 cm below its top to 50 cm
// above (robot links inside it stand on nothing and are dropped by the pipeline's upright_only).
perception::PipelineOptions worldFrameOptions(const scenario::TableSpec& table, const Eigen::Isometry3d& X_WC);

// Runs the pipeline on a sensor cloud in the camera frame (viewpoint at the origin, default
// working volume z in [0, 1.5] m).
PerceiveRun perceiveCloud(perception::PointCloud cloud, const std::string& input, uint64_t seed);

// Samples the scenario with `seed`, renders its first camera (with its noise model, noise drawn
// from the seed), takes the episode's first look at it (self filter, pipeline in the world
// frame) and scores it against the true objects.
// Throws scenario::SampleError / sim::SceneError as the episode runner does, std::invalid_argument
// when the scenario has no camera.
PerceiveRun perceiveScenario(const scenario::Scenario& scenario, uint64_t seed);

// Each true object of the instance matched to its nearest detection.
std::vector<GroundTruthError> groundTruthErrors(const scenario::SceneInstance& instance,
                                                const std::vector<perception::Detection>& detections);

// One error as JSON: object, shape, detected, and when detected the detection and the errors.
nlohmann::json gtErrorJson(const GroundTruthError& error);

// perception.json content: detections, grasps (best first), notes, timings_ms, and gt_errors
// for a scenario.
nlohmann::json toJson(const PerceiveRun& run);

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
std::vector<sim::RgbdFrame> lookFrames(sim::Renderer& renderer, const sim::World& world, const scenario::Scenario& scenario,
                                       sim::RgbdFrame first, uint64_t seed, int capture, bool noise);

// The detection that is the target: the one whose points have the target's colour
// (scenario/colour.h: shading, highlights and a clipped channel aside), with its colour distance;
// -1 when none is within scenario::kMaxSameColourDistance or the cloud has no colour.
int matchTarget(const perception::PointCloud& cloud, const std::vector<perception::Detection>& detections,
                const std::array<float, 4>& rgba, double& distance);

// What the planner knows: each detection (a cylinder or a box), every cluster without one as
// the box that bounds it, and what a detection's cluster holds beside it as a box too. Names
// are the detections', never the scenario's; object i < detections.size() is detection i.
std::vector<scenario::ObjectInstance> perceivedObjects(const perception::PointCloud& cloud,
                                                  const perception::PerceptionResult& seen, double table_height);

// The target's grasp candidates (at most 24), best first; the width between the pads once
// closed is the detected object's width across the closing direction.
std::vector<planner::stages::GraspOption> graspsFor(const perception::PerceptionResult& seen, int detection);

// What the planner is told about the world, by perception or by the truth: the objects
// (obstacles and the target), which one is the target, and the target's grasp options.
struct WorldModel {
  std::vector<scenario::ObjectInstance> objects;
  int target = -1;                                   // index into objects; -1 when no object can be the target
  std::vector<planner::stages::GraspOption> grasps;  // best first
};

// Perception's world model from a look: perceivedObjects, the target by colour (matchTarget,
// its colour distance in `colour_distance`) and its grasps.
WorldModel perceivedWorld(const Look& look, const std::array<float, 4>& target_rgba, double table_height,
                          double& colour_distance);

// The oracle's world model: the true objects where they are now and the true target, with grasp
// candidates generated on the true cylinder or box exactly as perception generates them on a
// detected one (same candidates, clearance test and score; the cloud of `frame` without the robot's
// points gives the neighbours the fingers must miss). The same stage machine then plans and
// executes: the oracle differs from perception only in what it is told.
WorldModel trueWorld(const sim::World& world, const sim::RgbdFrame& frame, const scenario::TableSpec& table, int target);

}  // namespace graspsim::runner
