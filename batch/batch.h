// graspsim batch: many seeds of many scenarios over N worker processes (`graspsim worker`, one
// episode at a time each). Results are appended to DIR/episodes.jsonl as each episode ends (a killed batch
// loses only the episodes in flight, and --resume runs what is missing); DIR/summary.json
// gives per-scenario rates with Wilson intervals, sorted by scenario and seed, never in finish
// order. A crash of an episode is the outcome `crashed`, one past the timeout `hung`: the batch
// goes on.
#pragma once

#include <string>

#include "results/outputs.h"
#include "suite/inputs.h"

namespace graspsim::batch {

enum class Keep { kAll, kFailures, kNone };  // which episodes keep their images, or recordings

struct BatchOptions {
  std::string out = "out/batch";
  int workers = 1;           // >= 1
  double timeout_s = 600.0;  // per episode, > 0
  bool resume = false;
  Keep keep = Keep::kFailures;
  // Which episodes keep a recording (DIR/<scenario>/<seed>/recording, with keyframes.jpg and
  // video.mp4 for a failure); every episode records, and a success drops it under kFailures.
  Keep record = Keep::kNone;
  bool quiet = false;   // no progress lines
  results::OutputFiles files;
  std::string shard;    // "i/N" when the inputs are one shard of a suite (selectShard)
  bool oracle = false;  // the world model is the truth (`graspsim run --oracle`)
  std::string program;  // the graspsim binary that runs one episode
  // The --plugin files every worker loads, and what the provenance says of them (RunInfo::plugins).
  std::vector<std::string> plugin_files;
  nlohmann::json plugins = nlohmann::json::array();
};

// Runs the batch; returns the exit code: 0 every episode ran (whatever its outcome), 2 bad
// input or an unwritable DIR (reported on stderr), 130 interrupted by Ctrl-C or 143 by SIGTERM
// (no more episodes start, the running ones finish; what finished is kept and summarised; a
// second signal kills the running episodes).
int runBatch(const suite::BatchInputs& inputs, const BatchOptions& options);

}  // namespace graspsim::batch
