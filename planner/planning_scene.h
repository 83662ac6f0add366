// The planner's world: the robot, the known static scene (table) and the objects as the planner
// believes them to be (from perception, never the simulator's ground truth), inflated by a
// padding and compiled into a MuJoCo model of its own.
#pragma once

#include <memory>
#include <vector>

#include "sim/scene.h"

namespace graspsim::planner {

// `objects` are what the planner knows (shape, size, pose; mass and friction are ignored);
// sizes grow by `padding` (m) on every side. The table is solid from its top to the floor.
std::shared_ptr<const sim::Scene> compilePlanningScene(const sim::Scenario& scenario,
                                                       std::vector<sim::ObjectInstance> objects,
                                                       double padding = 0.01);

}  // namespace graspsim::planner
