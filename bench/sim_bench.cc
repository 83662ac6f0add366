// Simulation benchmarks: our 1 kHz control step against bare mj_step on the same model, and the
// OSMesa RGB-D camera (render + readback + depth linearisation) at 640 x 480.
//
//   build/bin/sim_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <memory>

#include "scenario/sample.h"
#include "scenario/scenario.h"
#include "sim/camera.h"
#include "sim/controller.h"

namespace {

using namespace graspsim::sim;
using graspsim::scenario::Scenario;
using graspsim::scenario::SceneInstance;
using graspsim::scenario::sample;
using graspsim::scenario::loadScenario;

// The bundled scenario, seed 1: the arm at home holding still, the can on the table.
std::shared_ptr<const Scene> pickScene() {
  static const Scenario scenario = loadScenario("scenarios/pick_cylinder.yaml");
  static const std::shared_ptr<const Scene> scene = Scene::compile(sample(scenario, 1));
  return scene;
}

constexpr int kStepsPerBatch = 1000;  // one simulated second per batch

// Both step benchmarks start each batch from the same state and hold the arm at home, so they
// integrate the same motion; the bare one keeps the first step's torques constant.
template <class Step>
void stepBatches(benchmark::State& state, Step step) {
  const auto scene = pickScene();
  World world(scene);
  Controller controller(*scene);
  controller.hold(world.armQ());
  mj_forward(world.model(), world.data());
  controller.update(world.data(), world.data()->ctrl);
  mjData* start = mj_copyData(nullptr, world.model(), world.data());
  for (auto _ : state) {
    mj_copyData(world.data(), world.model(), start);
    for (int k = 0; k < kStepsPerBatch; ++k) step(world, controller);
    benchmark::DoNotOptimize(world.data()->qpos[0]);
  }
  mj_deleteData(start);
  state.SetItemsProcessed(state.iterations() * kStepsPerBatch);
  state.counters["realtime_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations() * kStepsPerBatch) * world.model()->opt.timestep,
      benchmark::Counter::kIsRate);
}

void BM_BareMjStep(benchmark::State& state) {
  stepBatches(state, [](World& w, const Controller&) { mj_step(w.model(), w.data()); });
}
BENCHMARK(BM_BareMjStep)->Unit(benchmark::kMillisecond);

void BM_ControlStep(benchmark::State& state) {
  stepBatches(state, [](World& w, const Controller& c) { controlStep(w, c); });
}
BENCHMARK(BM_ControlStep)->Unit(benchmark::kMillisecond);

// RGB + metric depth at 640 x 480 with readback; argument 1 turns shadows on.
void BM_RenderRgbd640x480(benchmark::State& state) {
  static const Scenario base = loadScenario("scenarios/pick_cylinder.yaml");
  SceneInstance inst = sample(base, 1);
  inst.cameras[0].shadows = state.range(0) != 0;
  const auto scene = Scene::compile(inst);
  World world(scene);
  Renderer renderer(scene);
  RgbdFrame frame;
  renderer.capture(world, 0, frame, nullptr);  // warm-up: first frame compiles shaders
  for (auto _ : state) {
    renderer.capture(world, 0, frame, nullptr);
    benchmark::DoNotOptimize(frame.depth.data());
  }
}
BENCHMARK(BM_RenderRgbd640x480)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
