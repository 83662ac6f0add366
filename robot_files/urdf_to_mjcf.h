// A URDF robot as an MJCF for MuJoCo 2.2 (read through urdfdom), so that `robot.model` may be
// a URDF. What MuJoCo needs and URDF does not say is filled in by documented rules, each with a
// note naming the joint:
//   - links become bodies at their parent joint's origin; revolute and continuous joints are
//     hinges, prismatic ones slides, fixed ones weld (floating and planar are refused);
//   - inertials are taken as written (a fixed link without one gets MuJoCo's estimate from
//     its geoms; a moving link without one is a lint error);
//   - <collision> geometry becomes the geoms (box, cylinder, sphere, STL/OBJ meshes resolved
//     through robot.packages or the URDF's folder); <visual> is not simulated;
//   - every actuated joint gets a torque motor with ctrlrange = +-effort, armature 0.1 kg m^2
//     on hinges (0.01 on slides) and the <dynamics> damping, or 0;
//   - the two finger joints of robot.names.gripper get graspsim's gripper drive instead: a
//     tendon of their sum, an equality that couples them, one force motor (robot.names
//     .gripper.actuator names it) and finger damping 100 N s/m; the pads (collision geoms named
//     by robot.names.gripper.pads) get the bundled pads' contact parameters.
// `graspsim lint`'s errors are refused first, so that nothing below sees a broken file.
#pragma once

#include <string>
#include <vector>

#include "robot_files/robot_file_error.h"
#include "scenario/scenario.h"

namespace graspsim::robot_files {

// The MJCF text; throws RobotFileError with every lint error ("file:line: error: ...") or a
// conversion error naming the file. Notes (lint warnings, the defaults applied) are appended.
std::string urdfToMjcf(const scenario::RobotSpec& robot, std::vector<std::string>& notes);

}  // namespace graspsim::robot_files
