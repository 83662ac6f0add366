// The batch family of commands:
//   graspsim batch SCENARIO_OR_SUITE... [--seeds 1-200|1,5,9-12] [--workers N] [--out DIR]
//       [--timeout-s T] [--resume] [--keep all|failures|none] [--shard I/N] [--junit FILE]
//       [--html FILE] [--write-baseline FILE] [--quiet]
//   graspsim compare BASELINE CANDIDATE [--alpha A] [--max-drop P] [--junit FILE] [--out FILE]
//   graspsim merge DIR... --out DIR [--allow-missing] [--junit FILE] [--html FILE]
//       [--write-baseline FILE]
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace graspsim::runner {

struct BatchArgs {
  std::vector<std::string> inputs;  // scenario or suite YAML files
  std::optional<std::string> seeds;
  std::optional<int> workers;  // default: the number of cores
  std::string out = "out/batch";
  double timeout_s = 600.0;
  bool resume = false;
  std::string keep = "failures";
  std::string record = "none";
  bool quiet = false;
  std::string junit;  // JUnit XML file, or empty
  std::string html;   // HTML report; empty: DIR/report.html
  std::string baseline;  // baseline file to write, or empty
  std::optional<std::string> shard;  // "i/N"
  bool oracle = false;
};

// Validates every input first (all errors, exit 2), then runs batch::runBatch. Returns its
// exit code.
int batchCommand(const BatchArgs& args);

struct CompareArgs {
  std::string baseline, candidate;  // batch directories or baseline files
  double alpha = 0.05;
  std::optional<double> max_drop;  // fraction, 0.05 = 5 points
  bool exact = false;              // any changed outcome fails (batch::CompareOptions)
  std::string junit;
  std::string out;  // compare.json; empty: CANDIDATE/compare.json for a directory, else ./compare.json
};

// Exit code: 0 pass, 1 regression, 2 bad input.
int compareCommand(const CompareArgs& args);

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
  bool allow_missing = false;
  std::string junit, html, baseline;
  bool quiet = false;
};

int mergeCommand(const MergeArgs& args);

}  // namespace graspsim::runner
