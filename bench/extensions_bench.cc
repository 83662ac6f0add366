// What the registry costs an episode per call (bench/RESULTS.md): making an instance by name,
// one virtual call, and an episode's whole call of its grasp generator (the call guarded, the
// answer checked, sorted and converted for the planner), each on a generator that does nothing,
// so that only the dispatch is timed; a grasp process's round trip; making a plugin's stage; and
// an episode observer's cost per control step (its WorldView built, its call guarded) beside the
// physics step it observes.
#include <benchmark/benchmark.h>

#include <graspsim/registry.h>

#include "extensions/grasp_process.h"
#include "extensions/registry_impl.h"
#include "runner/extensions.h"
#include "runner/plugin_observers.h"
#include "scenario/sample.h"
#include "scenario/scenario.h"
#include "sim/scene.h"
#include "support/grasp_request.h"

namespace {

using namespace graspsim;

class OneCandidate : public GraspGenerator {
 public:
  std::vector<GraspCandidate> generate(const GraspRequest&) override {
    GraspCandidate g;
    g.width = 0.06;
    g.score = 0.5;
    return {g};
  }
};

const std::string& trivialName() {
  static const std::string name = [] {
    registry().addGraspGenerator("bench.one", [] { return std::make_unique<OneCandidate>(); });
    return std::string("bench.one");
  }();
  return name;
}

using Request = graspsim::testing::EmptyGraspRequest;

void BM_RegistryMake(benchmark::State& state) {
  const std::string& name = trivialName();
  for (auto _ : state) benchmark::DoNotOptimize(registry().makeGraspGenerator(name));
}
BENCHMARK(BM_RegistryMake);

void BM_VirtualGenerate(benchmark::State& state) {
  std::unique_ptr<GraspGenerator> g = registry().makeGraspGenerator(trivialName());
  const Request r;
  const GraspRequest request = r.get();
  for (auto _ : state) benchmark::DoNotOptimize(g->generate(request));
}
BENCHMARK(BM_VirtualGenerate);

void BM_EpisodeGrasps(benchmark::State& state) {
  scenario::Scenario s;  // only its perception section is read
  s.perception.grasp_generator = trivialName();
  runner::EpisodeExtensions extensions(s);
  const Request r;
  const GraspRequest request = r.get();
  std::vector<std::string> notes;
  for (auto _ : state) benchmark::DoNotOptimize(extensions.grasps(request, notes));
}
BENCHMARK(BM_EpisodeGrasps);

// One request to examples/grasp_server.py (plain Python) and its answer, on a 640 x 480 cloud whose
// target has 5,000 points: the cloud written as PLY, the request's JSON line, the server's answer of
// 16 candidates read back. Run from the source root.
void BM_ProcessRoundTrip(benchmark::State& state) {
  Request r;
  r.cloud.width = 640;
  r.cloud.height = 480;
  for (int i = 0; i < 640 * 480; ++i) {
    r.cloud.points.emplace_back(0.001f * float(i % 640), 0.001f * float(i / 640), 0.8f);
    r.cloud.colors.push_back({100, 120, 140});
  }
  r.detections.clusters.emplace_back();
  for (int i = 0; i < 5000; ++i) r.detections.clusters[0].push_back(100000 + i);
  r.target.cluster = 0;
  r.target.size = Eigen::Vector3d(0.06, 0.06, 0.12);
  r.target.center = Eigen::Vector3d(0.5, 0.0, 0.06);
  r.gripper.max_stroke = 0.085;
  r.detections.objects = {r.target};
  const GraspRequest request = r.get();
  std::unique_ptr<GraspGenerator> g =
      extensions::makeProcessGraspGenerator({"python3", "examples/grasp_server.py"}, 10.0);
  for (auto _ : state) {
    const std::vector<GraspCandidate> candidates = g->generate(request);
    if (candidates.size() != 16) state.SkipWithError("the server did not answer its 16 candidates");
  }
}
BENCHMARK(BM_ProcessRoundTrip)->Unit(benchmark::kMillisecond);

class Still : public PropagatingStage {
 public:
  std::vector<StageMotion> propagate(const StageState&, const StageTools&) override { return {}; }
};

void BM_StageMake(benchmark::State& state) {
  static const bool added = [] {
    registry().addStage("bench.still", {.properties = {{.key = "angle", .min = 0, .max = 1}}},
                        [](const StageProperties&) { return std::make_unique<Still>(); });
    return true;
  }();
  (void)added;
  const StageProperties properties({{"angle", 0.5}});
  for (auto _ : state) benchmark::DoNotOptimize(registry().makeStage("bench.still", properties));
}
BENCHMARK(BM_StageMake);

// Looks at every step it is shown; the interval is the benchmark's argument.
class Quiet : public Observer {
 public:
  explicit Quiet(int interval) : interval_(interval) {}
  int stepInterval() const override { return interval_; }
  void stepped(const WorldView& world) override { sum_ += world.tcp.translation().z(); }
  std::map<std::string, double> metrics() const override { return {{"sum", sum_}}; }

 private:
  int interval_;
  double sum_ = 0.0;
};

sim::World& pickCylinderWorld() {  // run from the source root
  static const std::shared_ptr<const sim::Scene> scene =
      sim::Scene::compile(scenario::sample(scenario::loadScenario("scenarios/pick_cylinder.yaml"), 1));
  static sim::World world(scene);
  return world;
}

// The observers' share of a control step: PluginObservers::stepped with one observer that looks
// every `interval` steps (0: none named, the fan-out alone), inside a stage's execution (as the
// executor calls it: the crash handlers installed once for the stage) or not (each call
// installs and restores them).
void BM_ObserverStep(benchmark::State& state) {
  const int interval = static_cast<int>(state.range(0));
  const bool in_stage = state.range(1) != 0;
  static const bool added = [] {
    // As a plugin's: its calls are guarded (the crash line's signal handlers set and restored).
    extensions::startRegistering(registry(), "/bench/libquiet.so");
    registry().addObserver("bench.every", [] { return std::make_unique<Quiet>(1); });
    registry().addObserver("bench.tenth", [] { return std::make_unique<Quiet>(10); });
    extensions::stopRegistering(registry());
    return true;
  }();
  (void)added;
  std::vector<std::string> names;
  if (interval == 1) names = {"bench.every"};
  if (interval == 10) names = {"bench.tenth"};
  runner::PluginObservers observers(names, 0, nullptr);
  if (in_stage) observers.stageBegan("bench", 0.0);
  sim::World& world = pickCylinderWorld();
  long step = 0;
  for (auto _ : state) observers.stepped(world, ++step);
}
BENCHMARK(BM_ObserverStep)->ArgNames({"interval", "in_stage"})->ArgsProduct({{0, 1, 10}, {0, 1}});

// What it is compared with: one physics step of the same world (MuJoCo's mj_step).
void BM_PhysicsStep(benchmark::State& state) {
  sim::World& world = pickCylinderWorld();
  for (auto _ : state) mj_step(world.model(), world.data());
}
BENCHMARK(BM_PhysicsStep);

}  // namespace
BENCHMARK_MAIN();
