// The world models an episode's planner is told: perception's (perceivedWorld: what a look found,
// nothing of the simulator's truth) or the oracle's (trueWorld: the truth, with grasps generated
// on it as perception generates them on a detection).
#pragma once

#include <array>
#include <vector>

#include "perception/pipeline.h"
#include "planner/stages/robot_stages.h"
#include "runner/extensions.h"
#include "runner/look.h"
#include "scenario/sample.h"
#include "scenario/scenario.h"
#include "sim/camera.h"
#include "sim/scene.h"

namespace graspsim::runner {

// A mesh object as the primitive its perception and the oracle are measured against (see
// scenario::ObjectMesh::round): an upright cylinder of the body radius about the mesh's z axis over
// its full height, or its bounding box; same pose, mass and friction. Other shapes are returned
// as they are.
scenario::ObjectInstance primitiveOf(const scenario::ObjectInstance& o);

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

// What the planner is told about the world, by perception or by the truth: the objects
// (obstacles and the target), which one is the target, and the target's grasp options.
struct WorldModel {
  std::vector<scenario::ObjectInstance> objects;
  int target = -1;                                   // index into objects; -1 when no object can be the target
  std::vector<planner::stages::GraspOption> grasps;  // best first
};

// Perception's world model from a look: perceivedObjects and the target by colour (matchTarget,
// its colour distance in `colour_distance`); its grasps are the generator's (graspsFor).
WorldModel perceivedWorld(const Look& look, const std::array<float, 4>& target_rgba, double table_height,
                          double& colour_distance);

// The oracle's world model: the true objects where they are now and the true target; and in
// `truth` the look a grasp generator is shown on it: the cloud of `frame` without the robot's
// points, the true cylinder or box as its one detection, whose cluster is the points within 1 cm
// of its surface (the target's own points, which the fingers may touch; every other point gives
// the neighbours they must miss). The same generator, stage machine and judge then run: the
// oracle differs from perception only in what it is told.
WorldModel trueWorld(const sim::World& world, const sim::RgbdFrame& frame, const scenario::Scenario& scenario,
                     int target, Look& truth);

// The planner's grasps for detection `detection` of `look`: the scenario's grasp generator's
// candidates (EpisodeExtensions::grasps), asked with the world model's objects as the scene and
// the robot's base pose. The generator's notes in `notes`. Throws PluginFailure.
struct GraspQuery {
  const Look& look;
  int detection;
  const std::vector<scenario::ObjectInstance>& scene;
  Eigen::Isometry3d robot_base;
  uint64_t seed;
};
std::vector<planner::stages::GraspOption> graspsFor(EpisodeExtensions& extensions, const GraspQuery& query,
                                                    std::vector<std::string>& notes);

// A planner's grasp as perception's candidate on detection `object`, to draw or print it.
perception::GraspCandidate asCandidate(const planner::stages::GraspOption& grasp, int object);

}  // namespace graspsim::runner
