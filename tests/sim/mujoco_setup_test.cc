#include "sim/mujoco_setup.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

namespace graspsim::sim {
namespace {

TEST(MujocoSetupTest, HeaderAndLibraryVersionsAgree) { EXPECT_EQ(mujocoVersionMismatch(), ""); }

TEST(MujocoSetupTest, MujocoErrorsThrowInsteadOfExiting) {
  throwOnMujocoErrors();
  try {
    mju_error("stack overflow (a test)");
    FAIL() << "mju_error returned";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("stack overflow (a test)"), std::string::npos);
  }
}

}  // namespace
}  // namespace graspsim::sim
