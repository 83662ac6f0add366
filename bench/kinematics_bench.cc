// Kinematics of the bundled UR5e (scenarios/pick_cylinder.yaml, base yawed 180 deg): forward
// kinematics, the TCP Jacobian, closed-form IK (all solutions) and numeric DLS IK, with
// MuJoCo's own forward kinematics for scale; Cartesian paths and time parameterization built on
// them; the seven-joint fixture arm's FK and DLS IK beside them. Run from the project root:
//   build/bin/kinematics_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "planner/cartesian_path.h"
#include "planner/collision_checker.h"
#include "planner/dls_ik.h"
#include "planner/kinematics.h"
#include "planner/robot_model.h"
#include "planner/time_parameterization.h"
#include "planner/ur_ik.h"
#include "scenario/scenario.h"
#include "sim/scene.h"

namespace graspsim::planner {
namespace {

const ArmVector kHome = (ArmVector(6) << 0, -1.5708, 1.5708, -1.5708, -1.5708, 0).finished();
// A pre-grasp-like configuration over the table: the targets of the IK benchmarks.
const ArmVector kTarget = (ArmVector(6) << 0.3, -1.2, 1.5, -1.9, -1.6, 0.4).finished();

std::shared_ptr<const sim::Scene> bundledScene() {
  static const scenario::Scenario scenario = scenario::loadScenario("scenarios/pick_cylinder.yaml");
  static const std::shared_ptr<const sim::Scene> scene =
      sim::Scene::compile(scenario::sample(scenario, 1));
  return scene;
}

const RobotModel& bundledRobot() {
  static const RobotModel model = RobotModel::fromMujoco(*bundledScene());
  return model;
}

// Every joint frame, the flange and the TCP at q.
void runForwardKinematics(benchmark::State& state, const RobotModel& model, ArmVector q) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    const ChainPoses poses = forwardKinematics(model, q);
    benchmark::DoNotOptimize(poses.X_WT);
  }
}

void BM_ForwardKinematicsAllFrames(benchmark::State& state) { runForwardKinematics(state, bundledRobot(), kTarget); }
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
  for (int i = 0; i < kTarget.size(); ++i) d->qpos[scene->ids().arm_qpos[i]] = kTarget[i];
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

// DLS IK of one pose from one seed, with its iteration count (the same rng seed every time).
void runDlsIk(benchmark::State& state, const RobotModel& model, const ArmVector& target, const ArmVector& seed) {
  const DlsIk ik(model);
  const Eigen::Isometry3d X_WT = tcpPose(model, target);
  int iterations = 0;
  bool ok = false;
  for (auto _ : state) {
    std::mt19937_64 rng(1);
    const IkResult r = ik.solve(X_WT, seed, rng);
    iterations = r.iterations;
    ok = r.ok;
    benchmark::DoNotOptimize(r.q);
  }
  state.counters["iterations"] = iterations;
  state.counters["ok"] = ok;
}

void BM_DlsIkFromHome(benchmark::State& state) { runDlsIk(state, bundledRobot(), kTarget, kHome); }
BENCHMARK(BM_DlsIkFromHome)->Unit(benchmark::kMicrosecond);

// The seven-joint fixture arm (models/generic7r): its FK and DLS IK from its home
// to a pre-grasp-like pose, beside the six-joint arm's above.
const scenario::Scenario& redundantScenario() {
  static const scenario::Scenario scenario = scenario::loadScenario("scenarios/pick_cylinder_generic7r.yaml");
  return scenario;
}
const RobotModel& redundantRobot() {
  static const RobotModel model =
      RobotModel::fromMujoco(*sim::Scene::compile(scenario::sample(redundantScenario(), 1)));
  return model;
}
const ArmVector kTarget7 = (ArmVector(7) << -0.4, -0.5, -2.6, -2.1, -0.5, -0.8, -2.5).finished();

void BM_ForwardKinematicsAllFrames7R(benchmark::State& state) {
  runForwardKinematics(state, redundantRobot(), kTarget7);
}
BENCHMARK(BM_ForwardKinematicsAllFrames7R);

void BM_DlsIkFromHome7R(benchmark::State& state) {
  const std::vector<double>& home = redundantScenario().robot.home;
  runDlsIk(state, redundantRobot(), kTarget7, Eigen::Map<const ArmVector>(home.data(), std::ssize(home)));
}
BENCHMARK(BM_DlsIkFromHome7R)->Unit(benchmark::kMicrosecond);

// A 15 cm vertical lift from kTarget at 1 cm steps (16 waypoints); with the collision checker
// on the bundled scene when state.range(0) is 1 (every waypoint and the motion between).
Eigen::Isometry3d liftGoal() {
  Eigen::Isometry3d X_WT = tcpPose(bundledRobot(), kTarget);
  X_WT.translation().z() += 0.15;
  return X_WT;
}

void BM_CartesianLift15cm(benchmark::State& state) {
  const CartesianPlanner planner(bundledRobot());
  const scenario::SceneInstance& truth = bundledScene()->instance();
  const CollisionChecker checker(PlanningScene(*truth.scenario, truth.objects, 0.0));
  CartesianPathOptions options;
  if (state.range(0) == 1) options.checker = &checker;
  const Eigen::Isometry3d X_WT_goal = liftGoal();
  size_t waypoints = 0;
  for (auto _ : state) {
    const CartesianPathResult r = planner.plan(kTarget, X_WT_goal, options);
    waypoints = r.path.size();
    benchmark::DoNotOptimize(r.path.data());
  }
  state.counters["waypoints"] = static_cast<double>(waypoints);
}
BENCHMARK(BM_CartesianLift15cm)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The lift's 16 waypoints (range 0) or a 5-waypoint path with sharp corners, 4.3 rad of joint
// travel, as OMPL returns them (range 1).
std::vector<ArmVector> parameterizationPath(int which) {
  if (which == 0) return CartesianPlanner(bundledRobot()).plan(kTarget, liftGoal()).path;
  const ArmVector turn = (ArmVector(6) << 1.2, 0, 0, 0, 0, 0).finished();
  const ArmVector up = (ArmVector(6) << 0, -0.8, 0.6, 0, 0.5, -1.0).finished();
  return {kTarget, kTarget + turn, kTarget + turn + up, kTarget + up, kTarget};
}

void BM_TimeParameterization(benchmark::State& state) {
  const std::vector<ArmVector> path = parameterizationPath(static_cast<int>(state.range(0)));
  size_t knots = 0;
  double duration = 0;
  for (auto _ : state) {
    const sim::JointTrajectory traj = timeParameterize(path, bundledRobot());
    knots = traj.points().size();
    duration = traj.duration();
    benchmark::DoNotOptimize(traj.points().data());
  }
  state.counters["knots"] = static_cast<double>(knots);
  state.counters["duration_s"] = duration;
}
BENCHMARK(BM_TimeParameterization)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace graspsim::planner

BENCHMARK_MAIN();
