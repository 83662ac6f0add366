// The graspsim program: its subcommands parsed and dispatched.
//
//   graspsim run SCENARIO [--seed N] [--out DIR] [--oracle] [--explain] [--record [--record-every K]]
//   graspsim replay DIR [--video FILE] [--frames FILE] [--plot FILE] [--csv FILE] [--camera NAME]
//                   [--fps F] [--size WxH] [--shadows] [--verify] [--scenario FILE] [--force]
//   graspsim perceive INPUT [--seed N] [--out DIR]
//   graspsim plan SCENARIO [--queries N] [--seed S] [--planner NAME] [--budget S] [--out DIR]
//   graspsim batch SCENARIO_OR_SUITE... [--seeds RANGES] [--workers N] [--out DIR] [--timeout-s T]
//                  [--resume] [--keep all|failures|none] [--record all|failures|none] [--shard I/N]
//                  [--junit FILE] [--html FILE]
//                  [--write-baseline FILE] [--quiet]
//   graspsim compare BASELINE CANDIDATE [--alpha A] [--max-drop P] [--exact] [--junit FILE] [--out FILE]
//   graspsim merge DIR... --out DIR [--allow-missing] [--junit FILE] [--html FILE] [--write-baseline FILE]
//   graspsim lint ROBOT.urdf|ROBOT.xml [--package NAME=DIR]...
//
// Each subcommand is cli/<name>_command.{h,cc}: its options (addXCommand) and its run.
//
// Exit codes: 0 success (perceive: it ran; plan: all solved; batch: every episode ran; compare:
// no regression), 1 the episode (a query) failed or compare found a regression, 2 bad input or
// usage, 3 an internal error, 130 (143) a batch interrupted by Ctrl-C (SIGTERM).
#include "cli/program.h"

#include <CLI/CLI.hpp>

#include <exception>
#include <functional>
#include <iostream>
#include <utility>
#include <vector>

#include "cli/batch_command.h"
#include "cli/compare_command.h"
#include "cli/errors.h"
#include "cli/lint_command.h"
#include "cli/merge_command.h"
#include "cli/perceive_command.h"
#include "cli/plan_command.h"
#include "cli/replay_command.h"
#include "cli/run_command.h"
#include "cli/worker_command.h"
#include "sim/mujoco_setup.h"

namespace graspsim::cli {

int runProgram(int argc, char** argv) {
  if (const std::string mismatch = sim::mujocoVersionMismatch(); !mismatch.empty()) {
    std::cerr << "graspsim: error: " << mismatch << "\n";
    return kExitBadInput;
  }
  sim::throwOnMujocoErrors();
  CLI::App app{"graspsim: headless robot grasping scenarios in MuJoCo (no ROS, GPU or display)"};
  app.require_subcommand(1);

  // In the order of --help; each subcommand's arguments, then what runs it once parsed.
  RunArgs run;
  ReplayArgs replay;
  PerceiveArgs perceive;
  PlanArgs plan;
  BatchArgs batch;
  CompareArgs compare;
  MergeArgs merge;
  LintArgs lint;
  WorkerArgs worker;
  const std::vector<std::pair<CLI::App*, std::function<int()>>> commands = {
      {addRunCommand(app, run), [&] { return runCommand(run); }},
      {addReplayCommand(app, replay), [&] { return replayCommand(replay); }},
      {addPerceiveCommand(app, perceive), [&] { return perceiveCommand(perceive); }},
      {addPlanCommand(app, plan), [&] { return planCommand(plan); }},
      {addBatchCommand(app, batch), [&] { return batchCommand(batch); }},
      {addCompareCommand(app, compare), [&] { return compareCommand(compare); }},
      {addMergeCommand(app, merge), [&] { return mergeCommand(merge); }},
      {addLintCommand(app, lint), [&] { return lintCommand(lint); }},
      {addWorkerCommand(app, worker), [&] { return workerCommand(worker); }},
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitSuccess : kExitBadInput;
  }
  try {
    for (const auto& [command, runIt] : commands) {
      if (command->parsed()) return runIt();
    }
  } catch (const std::exception& e) {
    // Bad input is reported where it is read; anything else reaching here is our bug.
    std::cerr << "graspsim: internal error: " << e.what() << "\n";
    return kExitInternalError;
  }
  return kExitSuccess;
}

}  // namespace graspsim::cli
