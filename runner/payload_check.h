// Whether the arm can hold the scenario's target at all: a static check before any episode
// runs. A target heavier than the arm can carry at the reach the scenario asks for ends every
// such episode `overloaded`, which says nothing about the grasp; the user hears it up front.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace graspsim::runner {

// "file:line:column: warning: ..." lines (empty when the arm can hold it): the target at its
// heaviest (the mass's upper bound; a mesh's density over 32 draws) at the far corner of its
// position range from the base, raised task.lift above its centre height, held in a top grasp
// (the TCP pointing down) and in a side grasp (pointing away from the base). For every IK
// solution of each pose the joint torques that hold it still (the arm's own gravity from MuJoCo
// plus J^T of the load at the TCP) are compared with the actuators' limits; it warns when even
// the best solution of one grasp exceeds one, naming the grasp, the joint, the torque, the
// limit, the mass and the reach. Compiles the scene of the scenario's seed.
std::vector<std::string> payloadWarnings(const scenario::Scenario& sc);

}  // namespace graspsim::runner
