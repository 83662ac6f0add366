// Start-up check that the MuJoCo headers we compiled against match the library we run with.
#pragma once

#include <string>

namespace graspsim::sim {

// Empty when header and library versions agree; otherwise a message naming both.
std::string mujocoVersionMismatch();

}  // namespace graspsim::sim
