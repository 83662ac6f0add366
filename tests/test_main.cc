// GoogleTest main for all graspsim tests: a MuJoCo warning fails the running test unless the
// test announced it with ExpectMujocoWarnings.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <atomic>

#include "mujoco_warnings.h"

namespace graspsim::testing {
namespace {

std::atomic<int> g_expecting{0};
std::atomic<int> g_expected_seen{0};

void onMujocoWarning(const char* message) {
  if (g_expecting.load() > 0) {
    ++g_expected_seen;
    return;
  }
  ADD_FAILURE() << "unexpected MuJoCo warning: " << message;
}

}  // namespace

ExpectMujocoWarnings::ExpectMujocoWarnings() {
  ++g_expecting;
  g_expected_seen = 0;
}
ExpectMujocoWarnings::~ExpectMujocoWarnings() { --g_expecting; }
int ExpectMujocoWarnings::count() const { return g_expected_seen.load(); }

}  // namespace graspsim::testing

int main(int argc, char** argv) {
  mju_user_warning = graspsim::testing::onMujocoWarning;
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
