// Physical checks on the world's current state: contacts (after each stage and each step) and
// simulation faults.
#pragma once

#include <string>

#include "sim/scene.h"

namespace graspsim::sim {

struct PadContacts {
  bool left = false, right = false;
  bool both() const { return left && right; }
};

// Which finger pads touch the object (index into the scene's objects).
PadContacts padContacts(const World& world, int object);

// The first contact of a robot geom that is not allowed, as "'geom_a' vs 'geom_b'", or "" when
// there is none. Finger geoms (pads and fingers) touching `grasp_object` are allowed; pass -1
// to allow no object contact at all.
std::string unexpectedRobotContact(const World& world, int grasp_object);
// The same over any mjData of the scene whose contacts are current (e.g. a planner's own).
std::string unexpectedRobotContact(const Scene& scene, const mjData* d, int grasp_object);

// Why the simulation can no longer be trusted ("qacc is not finite at t = 1.234 s" style), or
// "" when it is sound: NaN/Inf in qpos/qvel, or MuJoCo's bad-qpos/qvel/qacc/ctrl warnings (after
// a bad qacc MuJoCo silently resets the state, so the warning counter is the only trace).
std::string simulationFault(const World& world);

}  // namespace graspsim::sim
