// Queries over the world's current contacts, for the physical checks after each stage.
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

}  // namespace graspsim::sim
