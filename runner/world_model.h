// The world models an episode's planner is told: perception's (perceivedWorld: what a look found,
// nothing of the simulator's truth) or the oracle's (trueWorld: the truth, with grasps generated
// on it as perception generates them on a detection).
#pragma once

#include <array>
#include <vector>

#include "perception/pipeline.h"
#include "planner/stages/robot_stages.h"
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
WorldModel trueWorld(const sim::World& world, const sim::RgbdFrame& frame, const scenario::TableSpec& table,
                     int target);

}  // namespace graspsim::runner
