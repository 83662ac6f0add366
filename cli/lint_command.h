// `graspsim lint ROBOT.urdf|ROBOT.xml`: the known traps of a robot description, each at its line.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace graspsim::cli {

struct LintArgs {
  std::string file;
  std::vector<std::string> packages;  // NAME=DIR
};

CLI::App* addLintCommand(CLI::App& app, LintArgs& args);

// Findings one a line, then a count; exit 0 without errors, 1 with errors, 2 unreadable.
int lintCommand(const LintArgs& args);

}  // namespace graspsim::cli
