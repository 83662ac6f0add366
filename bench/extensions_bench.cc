// What the registry costs an episode per call (bench/RESULTS.md): making an instance by name,
// one virtual call, and an episode's whole call of its grasp generator (the call guarded, the
// answer checked, sorted and converted for the planner), each on a generator that does nothing,
// so that only the dispatch is timed; and the built-in generator's own work beside them.
#include <benchmark/benchmark.h>

#include <graspsim/registry.h>

#include "runner/extensions.h"
#include "scenario/scenario.h"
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

}  // namespace
BENCHMARK_MAIN();
