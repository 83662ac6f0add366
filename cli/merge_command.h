// graspsim merge DIR... --out DIR [--allow-missing] [--junit FILE] [--html FILE]
//     [--write-baseline FILE] [--quiet]
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace graspsim::cli {

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
  bool allow_missing = false;
  std::string junit, html, baseline;
  bool quiet = false;
};

CLI::App* addMergeCommand(CLI::App& app, MergeArgs& args);

// Exit code: 0 merged, 2 an overlap, a changed scenario or missing episodes (without
// --allow-missing).
int mergeCommand(const MergeArgs& args);

}  // namespace graspsim::cli
