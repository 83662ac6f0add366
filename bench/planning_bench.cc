// Collision-check cost in the bundled scenario's planning scene, on uniformly random arm
// configurations: the planner's CollisionChecker against mj_collision on the same model.
//
//   build/bin/planning_bench --benchmark_repetitions=10 --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <numbers>
#include <random>
#include <vector>

#include "planner/collision_checker.h"
#include "planner/planning_scene.h"
#include "scenario/scenario.h"
#include "sim/scene.h"

namespace {

using namespace graspsim;

const scenario::Scenario& scenario() {
  static const scenario::Scenario s = scenario::loadScenario("scenarios/pick_cylinder.yaml");
  return s;
}

std::vector<sim::ArmVector> randomConfigurations() {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::vector<sim::ArmVector> qs(4096, sim::ArmVector(6));
  for (sim::ArmVector& q : qs) {
    for (int i = 0; i < q.size(); ++i) q[i] = angle(rng);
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
  const scenario::SceneInstance inst = scenario::sample(scenario(), 1);
  const planner::CollisionChecker checker(planner::PlanningScene(scenario(), inst.objects));
  state.counters["pairs"] = checker.pairCount();
  checkAll(state, checker);
}
BENCHMARK(BM_CollisionCheck_PlanningScene);

// The same model checked the way MuJoCo simulates it: mj_collision over every pair its filters
// leave, then a scan of the contacts for one that involves the robot. What the checker did
// before it listed its pairs itself.
void BM_CollisionCheck_MjCollisionBaseline(benchmark::State& state) {
  const scenario::SceneInstance inst = scenario::sample(scenario(), 1);
  const planner::PlanningScene planning(scenario(), inst.objects);
  const sim::Scene& scene = planning.model();
  sim::World world(planning.modelPtr());
  const mjModel* m = scene.model();
  mjData* d = world.data();
  const std::vector<sim::ArmVector> qs = randomConfigurations();
  size_t k = 0;
  int valid = 0;
  for (auto _ : state) {
    const sim::ArmVector& q = qs[k++ % qs.size()];
    for (int i = 0; i < q.size(); ++i) d->qpos[scene.ids().arm_qpos[i]] = q[i];
    mj_kinematics(m, d);
    mj_collision(m, d);
    bool ok = true;
    for (int c = 0; c < d->ncon && ok; ++c) {
      ok = !scene.isRobotBody(m->geom_bodyid[d->contact[c].geom1]) &&
           !scene.isRobotBody(m->geom_bodyid[d->contact[c].geom2]);
    }
    valid += ok;
  }
  state.counters["valid_fraction"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_CollisionCheck_MjCollisionBaseline);

}  // namespace

BENCHMARK_MAIN();
