// graspsim compare BASELINE CANDIDATE [--alpha A] [--max-drop P] [--exact] [--junit FILE]
//     [--out FILE]
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace graspsim::cli {

struct CompareArgs {
  std::string baseline, candidate;  // batch directories or baseline files
  double alpha = 0.05;
  std::optional<double> max_drop;  // fraction, 0.05 = 5 points
  bool exact = false;              // any changed outcome fails (results::CompareOptions)
  std::string junit;
  std::string out;  // compare.json; empty: CANDIDATE/compare.json for a directory, else ./compare.json
};

CLI::App* addCompareCommand(CLI::App& app, CompareArgs& args);

// Exit code: 0 pass, 1 regression, 2 bad input.
int compareCommand(const CompareArgs& args);

}  // namespace graspsim::cli
