// The perception pipeline on the real mug scene (PCL's test data) and on a rendered scene of
// three cylinders, per step, and the depth to cloud conversion at VGA. Run: build/bin/perception_bench --benchmark_repetitions=10
//   --benchmark_report_aggregates_only=true   (from the project root, for ../shared/data/).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "cli/perceive_command.h"
#include "perception/pcd_io.h"
#include "perception/pipeline.h"
#include "scenario/scenario.h"

namespace graspsim::perception {
namespace {

const char* kMugPcd = "../shared/data/table_scene_mug_stereo_textured.pcd";

const PointCloud& mugCloud() {
  static const PointCloud cloud = readPcd(kMugPcd);
  return cloud;
}

// Runs the pipeline once per iteration; the per-step wall times (ms, mean over the iterations)
// and the number of objects found are counters.
void benchmarkPipeline(benchmark::State& state, const PointCloud& cloud, const PipelineOptions& options) {
  PipelineTimings sum;
  size_t objects = 0;
  for (auto _ : state) {
    std::mt19937_64 rng(1);
    const PerceptionResult result = runPipeline(cloud, options, rng);
    benchmark::DoNotOptimize(result.grasps.candidates.data());
    objects = result.detections.size();
    sum.crop += result.timings.crop;
    sum.normals += result.timings.normals;
    sum.plane += result.timings.plane;
    sum.clusters += result.timings.clusters;
    sum.objects += result.timings.objects;
    sum.grasps += result.timings.grasps;
  }
  const double n = double(state.iterations());
  state.counters["crop_ms"] = sum.crop / n;
  state.counters["normals_ms"] = sum.normals / n;
  state.counters["plane_ms"] = sum.plane / n;
  state.counters["clusters_ms"] = sum.clusters / n;
  state.counters["objects_ms"] = sum.objects / n;
  state.counters["grasps_ms"] = sum.grasps / n;
  state.counters["n_objects"] = double(objects);
}

void BM_PipelineMug(benchmark::State& state) {
  if (!std::filesystem::exists(kMugPcd)) {
    state.SkipWithError("shared data file absent: ../shared/data/table_scene_mug_stereo_textured.pcd");
    return;
  }
  benchmarkPipeline(state, mugCloud(), PipelineOptions{});
}
BENCHMARK(BM_PipelineMug)->Unit(benchmark::kMillisecond);

// The rendered 640 x 480 frame of scenarios/three_cylinders.yaml (seed 1, noiseless), world
// frame, with the crop box and viewpoint of `graspsim perceive`. Rendering is not timed.
void BM_PipelineThreeCylindersRendered(benchmark::State& state) {
  static const cli::PerceiveRun run =
      cli::perceiveScenario(scenario::loadScenario("scenarios/three_cylinders.yaml"), 1);
  benchmarkPipeline(state, run.cloud, run.options);
}
BENCHMARK(BM_PipelineThreeCylindersRendered)->Unit(benchmark::kMillisecond);

void BM_CloudFromDepthVga(benchmark::State& state) {
  const common::PinholeIntrinsics K{640, 480, 525.0, 525.0, 319.5, 239.5};
  const std::vector<float> depth(size_t(K.width * K.height), 0.8f);
  const std::vector<uint8_t> rgb(depth.size() * 3, 100);
  for (auto _ : state) {
    PointCloud cloud = cloudFromDepth(depth.data(), rgb.data(), K, Eigen::Isometry3d::Identity());
    benchmark::DoNotOptimize(cloud.points.data());
  }
}
BENCHMARK(BM_CloudFromDepthVga)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace graspsim::perception

BENCHMARK_MAIN();
