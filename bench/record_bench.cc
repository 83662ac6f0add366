// What recording costs and what replay does, on the bundled scenarios: for each seed, the
// episode without a recorder and with one (stride 1, to a file), one right after the other so
// that the machine's drift hits both; the recording's size per simulated second; --verify on
// every recording (bit for bit); and the replay's frames per second at 640x480, rendering and
// encoding H.264, on one recording per scenario, with shadow maps of 2048 (the scene cameras'),
// 1024 (replay --shadows) and none (replay's default).
//
//   build/bin/record_bench [SEEDS=20] [scenario.yaml...]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "record/recorder.h"
#include "record/replay.h"
#include "record/verify.h"
#include "runner/run_episode.h"
#include "scenario/scenario.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace graspsim;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;
  std::vector<std::string> files;
  for (int i = 2; i < argc; ++i) files.emplace_back(argv[i]);
  if (files.empty()) {
    files = {"scenarios/pick_cylinder.yaml", "scenarios/pick_place_cylinder.yaml", "scenarios/clutter.yaml"};
  }
  runner::keepFreedMemory();
  const fs::path dir = fs::temp_directory_path() / "graspsim_record_bench";
  fs::create_directories(dir);
  std::printf("| scenario | seeds | episode without | with recording | cost (median of per-seed ratios) | "
              "recording per sim second | verify identical | replay frames/s (640x480, H.264; shadow map 2048 / 1024 / none) |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const std::string& file : files) {
    const scenario::Scenario sc = scenario::loadScenario(file);
    std::vector<double> plain, recorded, ratio, bytes_per_s;
    int identical = 0;
    std::vector<double> fps_by_shadow;  // shadow maps of 2048, 1024 (the default), none
    for (int seed = 1; seed <= seeds; ++seed) {
      auto t = Clock::now();
      runner::runEpisode(sc, static_cast<uint64_t>(seed), {.capture = false});
      plain.push_back(secondsSince(t));
      const std::string path = (dir / (sc.name + "_" + std::to_string(seed))).string();
      t = Clock::now();
      record::FileSink sink(path);
      record::Recorder recorder(sink, sc, static_cast<uint64_t>(seed), runner::WorldSource::kPerception);
      const runner::EpisodeResult r =
          runner::runEpisode(sc, static_cast<uint64_t>(seed), {.capture = false, .observer = &recorder});
      sink.close();
      recorded.push_back(secondsSince(t));
      ratio.push_back(recorded.back() / plain.back());
      bytes_per_s.push_back(static_cast<double>(fs::file_size(path)) / std::max(1e-3, r.sim_time_s));
      const record::Recording rec = record::readRecording(path);
      identical += record::verifyRecording(rec, sc).identical ? 1 : 0;
      if (seed == 1) {
        for (int shadow : {2048, 1024, 0}) {
          record::Replay replay(rec, sc, {.shadow_size = shadow});
          t = Clock::now();
          const std::size_t frames = replay.writeVideo((dir / "replay.mp4").string());
          fps_by_shadow.push_back(static_cast<double>(frames) / secondsSince(t));
        }
      }
      fs::remove(path);
    }
    std::printf("| %s | %d | %.0f ms | %.0f ms | %+.1f%% | %.0f kB | %d of %d | %.0f / %.0f / %.0f |\n",
                sc.name.c_str(), seeds, 1000 * median(plain), 1000 * median(recorded), 100 * (median(ratio) - 1),
                median(bytes_per_s) / 1000, identical, seeds, fps_by_shadow[0], fps_by_shadow[1], fps_by_shadow[2]);
    std::fflush(stdout);
  }
  fs::remove_all(dir);
  return 0;
}
