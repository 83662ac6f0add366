// graspsim batch SCENARIO_OR_SUITE... [--seeds 1-200|1,5,9-12] [--workers N] [--out DIR]
//     [--timeout-s T] [--resume] [--keep all|failures|none] [--record all|failures|none]
//     [--shard I/N] [--junit FILE] [--html FILE] [--write-baseline FILE] [--oracle] [--quiet]
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace graspsim::cli {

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

CLI::App* addBatchCommand(CLI::App& app, BatchArgs& args);

// Validates every input first (all errors, exit 2), then runs batch::runBatch. Returns its
// exit code.
int batchCommand(const BatchArgs& args);

}  // namespace graspsim::cli
