// `graspsim worker --keep K --record R [--oracle]`, started by `graspsim batch` (never by hand):
// runs the episodes of the job lines on its stdin (batch/job_line.h) one after the other.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace graspsim::cli {

struct WorkerArgs {
  std::string keep = "failures";  // which episodes keep their images: all, failures, none
  std::string record = "none";    // which keep a recording
  bool oracle = false;
};

CLI::App* addWorkerCommand(CLI::App& app, WorkerArgs& args);

// Exit code 0 at the end of its input.
int workerCommand(const WorkerArgs& args);

}  // namespace graspsim::cli
