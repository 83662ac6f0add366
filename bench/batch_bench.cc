// What the batch runner costs and gains: N seeds of a scenario run (a) by runEpisode in a loop
// in this process, (b) by `graspsim batch --workers 1` and (c) by `--workers 2`, one after the
// other, ROUNDS times over so that the machine's drift hits all three alike; prints each round's
// wall times, then the medians of the batch's overhead per episode against the loop and of the
// speed-up of 2 workers over 1, and the largest resident set of one episode process.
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
#include <string>

#include "runner/episode.h"
#include "sim/scenario.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double batch(const std::string& scenario, int n, int workers) {
  const fs::path out = fs::temp_directory_path() / ("graspsim_batch_bench_" + std::to_string(workers));
  fs::remove_all(out);
  const std::string cmd = std::string(GRASPSIM_BINARY) + " batch " + scenario + " --seeds 1-" + std::to_string(n) +
                          " --workers " + std::to_string(workers) + " --quiet --keep none --out " + out.string();
  const auto t = Clock::now();
  const int status = std::system(cmd.c_str());
  const double s = secondsSince(t);
  fs::remove_all(out);
  if (status != 0) {
    std::fprintf(stderr, "batch_bench: '%s' failed (%d)\n", cmd.c_str(), status);
    std::exit(1);
  }
  return s;
}

}  // namespace

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 100;
  const std::string scenario = argc > 2 ? argv[2] : "scenarios/pick_cylinder.yaml";
  const int rounds = argc > 3 ? std::max(1, std::atoi(argv[3])) : 3;
  const graspsim::sim::Scenario sc = graspsim::sim::loadScenario(scenario);
  graspsim::runner::keepFreedMemory();  // as the batch's workers do
  std::vector<double> overhead, speedup;
  std::printf("%d episodes of %s, %d rounds\n", n, scenario.c_str(), rounds);
  for (int round = 1; round <= rounds; ++round) {
    auto t = Clock::now();
    int ok = 0;
    for (int seed = 1; seed <= n; ++seed) ok += graspsim::runner::runEpisode(sc, seed, {.capture = false}).success();
    const double loop = secondsSince(t);
    const double one = batch(scenario, n, 1);
    const double two = batch(scenario, n, 2);
    overhead.push_back((one - loop) / loop);
    speedup.push_back(one / two);
    std::printf("round %d: loop %.1f s (%d successes), batch --workers 1 %.1f s (%+.1f%%, %+.0f ms per episode), "
                "--workers 2 %.1f s (%.2fx)\n",
                round, loop, ok, one, 100.0 * overhead.back(), 1000.0 * (one - loop) / n, two, speedup.back());
  }
  rusage children{};
  getrusage(RUSAGE_CHILDREN, &children);
  std::printf("median batch overhead against the loop: %+.1f%%\n", 100.0 * median(overhead));
  std::printf("median speed-up of 2 workers over 1: %.2fx\n", median(speedup));
  std::printf("largest episode process: %.0f MB resident\n", children.ru_maxrss / 1024.0);
  return 0;
}
