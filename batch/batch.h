// graspsim batch: many seeds of many scenarios over N worker processes (`graspsim worker`, one
// episode at a time each). Results are appended to DIR/episodes.jsonl as each episode ends (a killed batch
// loses only the episodes in flight, and --resume runs what is missing); DIR/summary.json
// gives per-scenario rates with Wilson intervals, sorted by scenario and seed, never in finish
// order. A crash of an episode is the outcome `crashed`, one past the timeout `hung`: the batch
// goes on.
#pragma once

#include <string>

#include "batch/inputs.h"

namespace graspsim::batch {

enum class Keep { kAll, kFailures, kNone };  // which episodes keep their images

struct BatchOptions {
  std::string out = "out/batch";
  int workers = 1;           // >= 1
  double timeout_s = 600.0;  // per episode, > 0
  bool resume = false;
  Keep keep = Keep::kFailures;
  bool quiet = false;   // no progress lines
  std::string junit;   // JUnit XML file to write, or empty
  std::string html;    // the HTML report; empty: DIR/report.html
  std::string program;  // the graspsim binary that runs one episode
};

// Runs the batch; returns the exit code: 0 every episode ran (whatever its outcome), 2 bad
// input or an unwritable DIR (reported on stderr), 130 interrupted (Ctrl-C; what finished is
// kept and summarised).
int runBatch(const BatchInputs& inputs, const BatchOptions& options);

}  // namespace graspsim::batch
