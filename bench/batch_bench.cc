// What the batch runner costs and gains: N seeds of a scenario run (a) by runEpisode in a loop
// in this process, (b) by `graspsim batch --workers 1` and (c) by `--workers 2`, one after the
// other; prints wall times, the batch's overhead per episode against the loop, the speed-up of
// 2 workers over 1, and the largest resident set of one episode process.
//
//   build/bin/batch_bench [N=100] [scenario.yaml=scenarios/pick_cylinder.yaml]
#include <sys/resource.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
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

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 100;
  const std::string scenario = argc > 2 ? argv[2] : "scenarios/pick_cylinder.yaml";
  const graspsim::sim::Scenario sc = graspsim::sim::loadScenario(scenario);
  auto t = Clock::now();
  int ok = 0;
  for (int seed = 1; seed <= n; ++seed) ok += graspsim::runner::runEpisode(sc, seed, {.capture = false}).success();
  const double loop = secondsSince(t);
  const double one = batch(scenario, n, 1);
  const double two = batch(scenario, n, 2);
  rusage children{};
  getrusage(RUSAGE_CHILDREN, &children);
  std::printf("%d episodes of %s (%d successes in the loop)\n", n, scenario.c_str(), ok);
  std::printf("runEpisode loop      %7.1f s  %6.1f episodes/min\n", loop, 60.0 * n / loop);
  std::printf("batch --workers 1    %7.1f s  %6.1f episodes/min  overhead %.1f%% (%.0f ms per episode)\n", one,
              60.0 * n / one, 100.0 * (one - loop) / loop, 1000.0 * (one - loop) / n);
  std::printf("batch --workers 2    %7.1f s  %6.1f episodes/min  speed-up over 1 worker %.2fx\n", two, 60.0 * n / two,
              one / two);
  std::printf("largest episode process: %.0f MB resident\n", children.ru_maxrss / 1024.0);
  return 0;
}
