#include "planner/dls_ik.h"

#include <gtest/gtest.h>

#include <chrono>

#include "planner/kinematics.h"
#include "planner/robot_model.h"
#include "planner_test_util.h"

namespace graspsim::planner {
namespace {

// Random reachable targets (the TCP pose of a random configuration), random start seeds, the
// default options (seeded random restarts included).
TEST(DlsIkTest, ConvergesOnAtLeast99PercentOfRandomReachablePoses) {
  const auto scene = testing::robotScene();
  const RobotModel model = RobotModel::fromMujoco(*scene);
  const DlsIk ik(model);
  std::mt19937_64 rng(5);
  int converged = 0, iterations = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int n = 0; n < 1000; ++n) {
    const Eigen::Isometry3d X_WT = tcpPose(model, testing::randomConfiguration(model, rng));
    const ArmVector seed = testing::randomConfiguration(model, rng);
    const IkResult r = ik.solve(X_WT, seed, rng);
    iterations += r.iterations;
    if (!r.ok) continue;
    ++converged;
    const Eigen::Isometry3d X = tcpPose(model, r.q);
    EXPECT_LT((X.translation() - X_WT.translation()).norm(), IkOptions{}.position_tolerance);
    EXPECT_LT(testing::rotationDistance(X.linear(), X_WT.linear()), IkOptions{}.rotation_tolerance);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RecordProperty("converged_of_1000", converged);
  std::printf(
      "DLS IK: converged on %d of 1000 random reachable poses, %.1f iterations/pose, %.2f "
      "ms/pose\n",
      converged, iterations / 1000.0, seconds * 1e3 / 1000);
  EXPECT_GE(converged, 990);
}

}  // namespace
}  // namespace graspsim::planner
