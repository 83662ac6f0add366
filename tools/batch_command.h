// graspsim batch SCENARIO_OR_SUITE... [--seeds 1-200|1,5,9-12] [--workers N] [--out DIR]
//     [--timeout-s T] [--resume] [--keep all|failures|none] [--junit FILE] [--html FILE] [--quiet]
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
  bool quiet = false;
  std::string junit;  // JUnit XML file, or empty
  std::string html;   // HTML report; empty: DIR/report.html
};

// Validates every input first (all errors, exit 2), then runs batch::runBatch. Returns its
// exit code.
int batchCommand(const BatchArgs& args);

}  // namespace graspsim::runner
