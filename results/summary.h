// What a batch's records say, in the forms users read: summary.json (per scenario and in total,
// with Wilson intervals, outcome and failure-layer counts, time quantiles and per-stage compute
// medians), JUnit XML for CI, and the console table. Everything is in (scenario, seed) order,
// never in the order episodes finished.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "suite/inputs.h"

namespace graspsim::results {

// The records of finished episodes (lines of episodes.jsonl) by (scenario name, seed).
using Records = std::map<std::pair<std::string, uint64_t>, nlohmann::json>;

// What summary.json says about how the batch ran, beside what the records say.
struct RunInfo {
  int workers = 1;
  double wall_s = 0.0;  // of this run of the batch
  int ran = 0;          // episodes this run finished (a resumed batch ran fewer than it holds)
  std::string shard;    // "i/N" for a shard of a suite; empty for a whole batch
  std::vector<std::string> merged_from;  // `graspsim merge`: the batch directories
  bool oracle = false;                   // the episodes' world model was the truth
  // The --plugin files the episodes ran with: each {file, sha256, built_against, names}.
  nlohmann::json plugins = nlohmann::json::array();
};

// summary.json: a block per entry of `inputs` (its episodes in `records`) and the total, and
// the provenance (graspsim version and git commit, MuJoCo version, scenario hashes and seeds,
// workers, host, date).
nlohmann::json summarise(const suite::BatchInputs& inputs, const Records& records, const RunInfo& run);

// JUnit XML as Jenkins and GitLab read it: a testsuite per scenario, a testcase per seed
// ("pick_cylinder[seed=7]", time = the episode's wall time), a failure element per failed
// episode with the outcome as its type and the cause in its message and text.
std::string junitXml(const suite::BatchInputs& inputs, const Records& records);

// The console table of a summary: a row per scenario with n, successes, rate, interval and
// outcome counts.
std::string summaryTable(const nlohmann::json& summary);

// Text made safe for XML and HTML: markup characters escaped, control characters XML 1.0 does
// not allow dropped.
std::string xmlEscaped(const std::string& text);

std::string percent(double fraction);  // 0.473 -> "47.3%"
std::string formatted(const char* format, double v);  // snprintf of one number: ("%.2f s", 1.5)

}  // namespace graspsim::results
