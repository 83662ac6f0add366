// graspsim: command-line entry point.
#include <CLI/CLI.hpp>
#include <iostream>

#include "sim/mujoco_version.h"

int main(int argc, char** argv) {
  if (const std::string mismatch = graspsim::sim::mujocoVersionMismatch(); !mismatch.empty()) {
    std::cerr << "graspsim: error: " << mismatch << "\n";
    return 2;
  }
  CLI::App app{"graspsim: headless robot grasping scenarios in MuJoCo"};
  app.require_subcommand(1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return 0;
}
