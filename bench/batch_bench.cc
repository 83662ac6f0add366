// What the batch runner costs and gains: N seeds of a scenario run (a) by runEpisode in a loop
// in this process, (b) by `graspsim batch --workers 1` and (c) by `--workers 2`, one after the
// other, ROUNDS times over so that the machine's drift hits all three alike. Prints each round's
// wall times, then medians: the batch against the loop; the batch's own work against the sum of
// its episodes' runEpisode times (robust to one process running episodes faster than another,
// which on a shared VM varies by 10-20%); the speed-up of 2 workers over 1; and the largest
// resident set of one episode process.
//
//   build/bin/batch_bench [N=100] [scenario.yaml=scenarios/pick_cylinder.yaml] [ROUNDS=3]
#include <sys/resource.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <vector>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "runner/run_episode.h"
#include "scenario/scenario.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct BatchRun {
  double wall_s;      // the whole command
  double episodes_s;  // the sum of its episodes' own runEpisode wall times (episodes.jsonl)
};

BatchRun batch(const std::string& scenario, int n, int workers) {
  const fs::path out = fs::temp_directory_path() / ("graspsim_batch_bench_" + std::to_string(workers));
  fs::remove_all(out);
  const std::string cmd = std::string(GRASPSIM_BINARY) + " batch " + scenario + " --seeds 1-" + std::to_string(n) +
                          " --workers " + std::to_string(workers) + " --quiet --keep none --out " + out.string();
  const auto t = Clock::now();
  const int status = std::system(cmd.c_str());
  const double s = secondsSince(t);
  if (status != 0) {
    std::fprintf(stderr, "batch_bench: '%s' failed (%d)\n", cmd.c_str(), status);
    std::exit(1);
  }
  double episodes_s = 0.0;
  std::ifstream log(out / "episodes.jsonl");
  for (std::string line; std::getline(log, line);) episodes_s += nlohmann::json::parse(line).at("wall_time_s").get<double>();
  fs::remove_all(out);
  return {s, episodes_s};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 100;
  const std::string scenario = argc > 2 ? argv[2] : "scenarios/pick_cylinder.yaml";
  const int rounds = argc > 3 ? std::max(1, std::atoi(argv[3])) : 3;
  const graspsim::scenario::Scenario sc = graspsim::scenario::loadScenario(scenario);
  graspsim::runner::keepFreedMemory();  // as the batch's workers do
  std::vector<double> overhead, machinery, speedup;
  std::printf("%d episodes of %s, %d rounds\n", n, scenario.c_str(), rounds);
  for (int round = 1; round <= rounds; ++round) {
    auto t = Clock::now();
    int ok = 0;
    for (int seed = 1; seed <= n; ++seed) ok += graspsim::runner::runEpisode(sc, seed, {.capture = false}).success();
    const double loop = secondsSince(t);
    const BatchRun one = batch(scenario, n, 1);
    const BatchRun two = batch(scenario, n, 2);
    overhead.push_back((one.wall_s - loop) / loop);
    machinery.push_back((one.wall_s - one.episodes_s) / one.episodes_s);
    speedup.push_back(one.wall_s / two.wall_s);
    std::printf("round %d: loop %.1f s (%d successes); batch --workers 1 %.1f s (%+.1f%% against the loop, its "
                "episodes %.1f s, the batch's own %.0f ms per episode); --workers 2 %.1f s (%.2fx)\n",
                round, loop, ok, one.wall_s, 100.0 * overhead.back(), one.episodes_s,
                1000.0 * (one.wall_s - one.episodes_s) / n, two.wall_s, speedup.back());
    std::fflush(stdout);
  }
  rusage children{};
  getrusage(RUSAGE_CHILDREN, &children);
  std::printf("median batch overhead against the loop: %+.1f%%\n", 100.0 * median(overhead));
  std::printf("median cost of the batch's own work (processes, pipes, result files, records, summary) against "
              "its episodes' time: %+.1f%%\n",
              100.0 * median(machinery));
  std::printf("median speed-up of 2 workers over 1: %.2fx\n", median(speedup));
  std::printf("largest episode process: %.0f MB resident\n", children.ru_maxrss / 1024.0);
  return 0;
}
