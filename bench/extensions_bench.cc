// What the registry costs an episode per call (bench/RESULTS.md): making an instance by name,
// one virtual call, and an episode's whole call of its grasp generator (the call guarded, the
// answer checked, sorted and converted for the planner), each on a generator that does nothing,
// so that only the dispatch is timed; and a grasp process's round trip.
#include <benchmark/benchmark.h>

#include <graspsim/registry.h>

#include "extensions/grasp_process.h"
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

}  // namespace
BENCHMARK_MAIN();
