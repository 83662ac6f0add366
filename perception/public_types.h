// Perception's detections and grasp candidates as the public API has them
// (include/graspsim/perception.h), and back: a plugin's detector or generator speaks the public
// types, the pipeline and the world model perception's. Float to double and back is exact, so a
// detection or candidate that goes through both is the one it was.
#pragma once

#include <graspsim/perception.h>

#include "perception/grasp.h"
#include "perception/pipeline.h"

namespace graspsim::perception {

graspsim::Detection toPublic(const Detection& detection);
Detection fromPublic(const graspsim::Detection& detection);

// The pose from position and orientation; the width is the object's, not the opening.
graspsim::GraspCandidate toPublic(const GraspCandidate& candidate);
// For drawing and printing: the opening is the object's width plus the gripper's clearance,
// within its stroke; an approach within 45 degrees of straight down is a top grasp.
GraspCandidate fromPublic(const graspsim::GraspCandidate& candidate, int object, const GripperSpec& gripper);

// The pipeline's clusters, detections and notes; and back (no plane, no grasps, no timings).
graspsim::Detections toPublic(const PerceptionResult& result);
PerceptionResult fromPublic(const graspsim::Detections& detections);

// Pipeline options for a cloud in the world frame seen from X_WC: the camera position as the
// viewpoint, the working volume over the table's x/y extent from 5 cm below its top to 50 cm
// above (robot links inside it stand on nothing and are dropped by the pipeline's upright_only).
PipelineOptions worldFrameOptions(const graspsim::TableView& table, const Eigen::Isometry3d& X_WC);

}  // namespace graspsim::perception
