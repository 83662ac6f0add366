// Process-wide MuJoCo set-up: the header/library version check at start-up, and MuJoCo errors
// turned into exceptions instead of MuJoCo's default of printing and exiting the process.
#pragma once

#include <stdexcept>
#include <string>

namespace graspsim::sim {

// Empty when header and library versions agree; otherwise a message naming both.
std::string mujocoVersionMismatch();

class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// From now on a MuJoCo error (mju_error: e.g. a stack overflow) throws MujocoError.
void throwOnMujocoErrors();

}  // namespace graspsim::sim
