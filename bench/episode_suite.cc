// Grasp success and wall time over many seeds: the episode with perception's world model (the
// default `graspsim run`) against the same episode told the truth (`--oracle`: true objects,
// grasps generated on the true target), side by side, one episode at a time on one core. The
// planner, executor and judge are the same: the difference is what perception costs.
//
//   build/bin/episode_suite [N=100] [scenario.yaml ...]
//
// Default scenarios: pick_cylinder, pick_place_cylinder, clutter. Prints one markdown table of outcomes
// and timings, and one of the stage machine's per-stage compute time.
#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "runner/run_episode.h"
#include "runner/run_episode.h"
#include "scenario/scenario.h"

namespace {

using namespace graspsim;

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

struct Tally {
  int runs = 0, successes = 0;
  std::map<std::string, int> outcomes;
  std::vector<double> wall_s, sim_s;
  std::map<std::string, std::vector<double>> phase_ms;  // timings_ms per phase
  std::map<std::string, std::vector<double>> stage_ms;  // task tree: top-level stages

  void add(const runner::EpisodeResult& r) {
    ++runs;
    successes += r.success();
    ++outcomes[runner::outcomeName(r.outcome())];
    wall_s.push_back(r.wall_time_s);
    sim_s.push_back(r.sim_time_s);
    for (const auto& [phase, ms] : r.timings_ms) phase_ms[phase].push_back(ms);
    if (!r.task.is_null()) {
      for (const auto& stage : r.task["children"]) stage_ms[stage["name"]].push_back(stage["time_ms"].get<double>());
    }
  }
  std::string outcomeText() const {
    std::string text;
    for (const auto& [name, n] : outcomes) {
      if (!text.empty()) text += ", ";
      text += name + " " + std::to_string(n);
    }
    return text;
  }
};

void printRow(const std::string& scenario, const char* mode, const Tally& t) {
  auto phase = [&](const char* name) {
    const auto it = t.phase_ms.find(name);
    return it == t.phase_ms.end() ? 0.0 : quantile(it->second, 0.5);
  };
  std::printf("| %s | %s | %d/%d | %s | %.3f s | %.3f s | %.2f s | %.0f | %.0f | %.0f | %.0f |\n", scenario.c_str(), mode,
              t.successes, t.runs, t.outcomeText().c_str(), quantile(t.wall_s, 0.5), quantile(t.wall_s, 0.95),
              quantile(t.sim_s, 0.5), phase("build"), phase("perceive"), phase("plan"), phase("control"));
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::max(1, std::atoi(argv[1])) : 100;
  std::vector<std::string> files;
  for (int i = 2; i < argc; ++i) files.emplace_back(argv[i]);
  if (files.empty()) {
    files = {"scenarios/pick_cylinder.yaml", "scenarios/pick_place_cylinder.yaml", "scenarios/clutter.yaml"};
  }
  runner::keepFreedMemory();  // as the batch's workers do
  std::printf("| scenario | grasp source | success | outcomes | median wall | p95 wall | median sim | build ms | perceive ms | plan ms | control ms |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  std::vector<std::pair<std::string, Tally>> stage_tallies;
  for (const std::string& file : files) {
    try {
      const scenario::Scenario s = scenario::loadScenario(file);
      Tally perceived, oracle;
      for (uint64_t seed = 1; seed <= static_cast<uint64_t>(n); ++seed) {
        perceived.add(runner::runEpisode(s, seed, {.capture = false}));
        oracle.add(runner::runEpisode(s, seed, {.capture = false, .world = runner::WorldSource::kGroundTruth}));
      }
      printRow(s.name, "perception", perceived);
      if (oracle.runs > 0) printRow(s.name, "ground truth (--oracle)", oracle);
      stage_tallies.emplace_back(file, perceived);
    } catch (const std::exception& e) {  // bad scenario, unsampleable seed, unbuildable task
      std::fprintf(stderr, "episode_suite: %s\n", e.what());
      return 2;
    }
  }
  std::printf("\nStage machine, compute time per top-level stage (median ms over the seeds):\n\n");
  for (const auto& [name, t] : stage_tallies) {
    std::printf("- %s:", name.c_str());
    for (const auto& [stage, ms] : t.stage_ms) std::printf(" %s %.1f;", stage.c_str(), quantile(ms, 0.5));
    std::printf("\n");
  }
  return 0;
}
