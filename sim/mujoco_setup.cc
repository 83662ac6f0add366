#include "sim/mujoco_setup.h"

#include <mujoco/mujoco.h>

#include <string>

namespace graspsim::sim {

std::string mujocoVersionMismatch() {
  if (mj_version() == mjVERSION_HEADER) return {};
  return "MuJoCo header version " + std::to_string(mjVERSION_HEADER) +
         " does not match library version " + std::to_string(mj_version()) +
         "; rebuild graspsim against the installed libmujoco-dev";
}

namespace {
void throwMujocoError(const char* message) { throw MujocoError(std::string("MuJoCo error: ") + message); }
}  // namespace

void throwOnMujocoErrors() { mju_user_error = throwMujocoError; }

}  // namespace graspsim::sim
