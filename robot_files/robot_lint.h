// `graspsim lint ROBOT.urdf|.xml`: the known traps of robot description files, at their lines:
// a URDF's are urdf_lint.h's; an MJCF gets the checks of robot_file (keywords newer than MuJoCo
// 2.2) and MuJoCo's own compile.
#pragma once

#include <string>

#include "robot_files/urdf_lint.h"

namespace graspsim::robot_files {

LintReport lintRobotFile(const std::string& path, const LintOptions& options = {});

}  // namespace graspsim::robot_files
