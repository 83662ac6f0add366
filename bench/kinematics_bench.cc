// Kinematics of the bundled UR5e (scenarios/pick_cylinder.yaml, base yawed 180 deg): forward
// kinematics, the TCP Jacobian, closed-form IK (all solutions) and numeric DLS IK, with
// MuJoCo's own forward kinematics for scale. Run from the project root:
//   build/bin/kinematics_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>

#include "planner/dls_ik.h"
#include "planner/kinematics.h"
#include "planner/robot_model.h"
#include "planner/ur_ik.h"
#include "sim/scenario.h"
#include "sim/scene.h"

namespace graspsim::planner {
namespace {

const ArmVector kHome = (ArmVector() << 0, -1.5708, 1.5708, -1.5708, -1.5708, 0).finished();
// A pre-grasp-like configuration over the table: the targets of the IK benchmarks.
const ArmVector kTarget = (ArmVector() << 0.3, -1.2, 1.5, -1.9, -1.6, 0.4).finished();

std::shared_ptr<const sim::Scene> bundledScene() {
  static const sim::Scenario scenario = sim::loadScenario("scenarios/pick_cylinder.yaml");
  static const std::shared_ptr<const sim::Scene> scene =
      sim::Scene::compile(sim::sample(scenario, 1));
  return scene;
}

const RobotModel& bundledRobot() {
  static const RobotModel model = RobotModel::fromMujoco(*bundledScene());
  return model;
}

void BM_ForwardKinematicsAllFrames(benchmark::State& state) {
  const RobotModel& model = bundledRobot();
  ArmVector q = kTarget;
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    const ChainPoses poses = forwardKinematics(model, q);
    benchmark::DoNotOptimize(poses.X_WT);
  }
}
BENCHMARK(BM_ForwardKinematicsAllFrames);

void BM_TcpPose(benchmark::State& state) {
  const RobotModel& model = bundledRobot();
  ArmVector q = kTarget;
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    const Eigen::Isometry3d X_WT = tcpPose(model, q);
    benchmark::DoNotOptimize(X_WT);
  }
}
BENCHMARK(BM_TcpPose);

void BM_TcpJacobian(benchmark::State& state) {
  const RobotModel& model = bundledRobot();
  ArmVector q = kTarget;
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    const Jacobian J = tcpJacobian(model, q);
    benchmark::DoNotOptimize(J);
  }
}
BENCHMARK(BM_TcpJacobian);

// For scale: mj_kinematics over the whole scene (robot, gripper, object) on a scratch mjData.
void BM_MujocoKinematics(benchmark::State& state) {
  const auto scene = bundledScene();
  mjData* d = mj_makeData(scene->model());
  for (int i = 0; i < kArmDof; ++i) d->qpos[scene->ids().arm_qpos[i]] = kTarget[i];
  for (auto _ : state) {
    mj_kinematics(scene->model(), d);
    benchmark::DoNotOptimize(d->site_xpos);
  }
  mj_deleteData(d);
}
BENCHMARK(BM_MujocoKinematics);

void BM_UrIkAllSolutions(benchmark::State& state) {
  const UrIk ik(bundledRobot());
  const Eigen::Isometry3d X_WT = tcpPose(bundledRobot(), kTarget);
  int count = 0;
  for (auto _ : state) {
    const IkSolutions solutions = ik.solveTcp(X_WT, kHome);
    count = solutions.count;
    benchmark::DoNotOptimize(solutions.q.data());
  }
  state.counters["solutions"] = count;
}
BENCHMARK(BM_UrIkAllSolutions);

void BM_DlsIkFromHome(benchmark::State& state) {
  DlsIk ik(bundledScene());
  const Eigen::Isometry3d X_WT = ik.tcpPose(kTarget);
  int iterations = 0;
  bool ok = false;
  for (auto _ : state) {
    std::mt19937_64 rng(1);
    const IkResult r = ik.solve(X_WT, kHome, rng);
    iterations = r.iterations;
    ok = r.ok;
    benchmark::DoNotOptimize(r.q);
  }
  state.counters["iterations"] = iterations;
  state.counters["ok"] = ok;
}
BENCHMARK(BM_DlsIkFromHome)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace graspsim::planner

BENCHMARK_MAIN();
