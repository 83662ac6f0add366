// Collision-check cost in the bundled scenario's planning scene, on uniformly random arm
// configurations: the planner's solid table against the simulation's 5 cm slab.
//
//   build/bin/planning_bench --benchmark_repetitions=10 --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "planner/collision_checker.h"
#include "planner/planning_scene.h"
#include "sim/scenario.h"

namespace {

using namespace graspsim;

const sim::Scenario& scenario() {
  static const sim::Scenario s = sim::loadScenario("scenarios/pick_cylinder.yaml");
  return s;
}

std::vector<sim::ArmVector> randomConfigurations() {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::vector<sim::ArmVector> qs(4096);
  for (sim::ArmVector& q : qs) {
    for (int i = 0; i < sim::kArmDof; ++i) q[i] = angle(rng);
  }
  return qs;
}

void checkAll(benchmark::State& state, const planner::CollisionChecker& checker) {
  const std::vector<sim::ArmVector> qs = randomConfigurations();
  size_t k = 0;
  int valid = 0;
  for (auto _ : state) {
    valid += checker.isValid(qs[k++ % qs.size()]);
  }
  state.counters["valid_fraction"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
}

// The planning scene as the planner builds it: padded objects, the table solid to the floor.
void BM_CollisionCheck_PlanningScene(benchmark::State& state) {
  const sim::SceneInstance inst = sim::sample(scenario(), 1);
  const planner::CollisionChecker checker(planner::compilePlanningScene(scenario(), inst.objects));
  checkAll(state, checker);
}
BENCHMARK(BM_CollisionCheck_PlanningScene);

// The same objects, padded the same, on the simulation's 5 cm table slab.
void BM_CollisionCheck_ThinTableSlab(benchmark::State& state) {
  sim::SceneInstance inst = sim::sample(scenario(), 1);
  for (sim::ObjectInstance& o : inst.objects) {
    o.radius += 0.01;
    o.size += Eigen::Vector3d::Constant(0.02);
    o.height += 0.02;
  }
  const planner::CollisionChecker checker(sim::Scene::compile(inst));
  checkAll(state, checker);
}
BENCHMARK(BM_CollisionCheck_ThinTableSlab);

}  // namespace

BENCHMARK_MAIN();
