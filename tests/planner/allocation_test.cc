// The kinematics hot paths allocate nothing: counted by replacing the global operator new in
// this test binary only.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "planner/kinematics.h"
#include "planner/ur_ik.h"
#include "planner_test_util.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace graspsim::planner {
namespace {

TEST(AllocationTest, ForwardKinematicsJacobianAndUrIkAllocateNothing) {
  const RobotModel model = RobotModel::fromMujoco(*testing::robotScene());
  const UrIk ik(model);
  std::mt19937_64 rng(1);
  const ArmVector q = testing::randomConfiguration(model, rng);
  const long before = g_allocations.load();
  ASSERT_GT(before, 0) << "the counting operator new is not in use";
  const ChainPoses poses = forwardKinematics(model, q);
  const Jacobian J = tcpJacobian(model, poses);
  const IkSolutions solutions = ik.solveTcp(tcpPose(model, q), q);
  const long allocations = g_allocations.load() - before;
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(solutions.count, 0);
  EXPECT_FALSE(J.hasNaN());
}

}  // namespace
}  // namespace graspsim::planner
