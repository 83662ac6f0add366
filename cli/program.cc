// The graspsim program: its subcommands parsed and dispatched.
//
//   graspsim run SCENARIO [--seed N] [--out DIR] [--oracle] [--explain] [--record [--record-every K]]
//   (run, replay, perceive, plan, batch: [--plugin FILE.so]...)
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

#include <graspsim/plugin.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>

namespace graspsim::cli {

namespace {

// Loads each plugin in a child process first: a plugin that crashes while registering is a clear
// error before any worker starts, not a dead batch. False after printing why.
bool pluginsLoadInAChild(const std::vector<std::string>& files) {
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = ::fork();
  if (pid < 0) return true;  // no child: the load in the batch itself reports what it finds
  if (pid == 0) {
    try {
      for (const std::string& f : files) loadPlugin(f);
    } catch (const InputError& e) {
      ::_exit(kExitBadInput);  // the batch's own load prints it
    }
    ::_exit(0);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) {
    std::cerr << "graspsim batch: error: a plugin crashed while registering (" << ::strsignal(WTERMSIG(status))
              << "): " << (files.size() == 1 ? files.front() : "one of the --plugin files, named above") << "\n";
    return false;
  }
  return true;
}

// The --plugin files, loaded before the command runs; false after printing why.
bool loadPlugins(const std::vector<std::string>& files, bool in_a_child_first) {
  if (files.empty()) return true;
  if (in_a_child_first && !pluginsLoadInAChild(files)) return false;
  try {
    for (const std::string& f : files) loadPlugin(f);
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return false;
  }
  return true;
}

}  // namespace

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
  struct Command {
    CLI::App* app;
    std::function<int()> run;
    bool plugins = false;  // runs episodes (or plans, or perceives): takes --plugin
  };
  const std::vector<Command> commands = {
      {addRunCommand(app, run), [&] { return runCommand(run); }, true},
      {addReplayCommand(app, replay), [&] { return replayCommand(replay); }, true},
      {addPerceiveCommand(app, perceive), [&] { return perceiveCommand(perceive); }, true},
      {addPlanCommand(app, plan), [&] { return planCommand(plan); }, true},
      {addBatchCommand(app, batch), [&] { return batchCommand(batch); }, true},
      {addCompareCommand(app, compare), [&] { return compareCommand(compare); }},
      {addMergeCommand(app, merge), [&] { return mergeCommand(merge); }},
      {addLintCommand(app, lint), [&] { return lintCommand(lint); }},
      {addWorkerCommand(app, worker), [&] { return workerCommand(worker); }, true},
  };
  // Plugins load from the command line only: a scenario never names native code to run.
  std::vector<std::string> plugin_files;
  for (const Command& command : commands) {
    if (!command.plugins) continue;
    command.app->add_option("--plugin", plugin_files,
                        "A plugin (a shared library built with <graspsim/plugin.h>) whose detectors and grasp "
                        "generators the scenarios may name; repeatable");
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitSuccess : kExitBadInput;
  }
  // batch loads them in a child first, then itself (to check the scenarios' names), then each
  // worker (given the same --plugin files).
  if (!loadPlugins(plugin_files, app.got_subcommand("batch"))) return kExitBadInput;
  try {
    for (const Command& command : commands) {
      if (command.app->parsed()) return command.run();
    }
  } catch (const std::exception& e) {
    // Bad input is reported where it is read; anything else reaching here is our bug.
    std::cerr << "graspsim: internal error: " << e.what() << "\n";
    return kExitInternalError;
  }
  return kExitSuccess;
}

}  // namespace graspsim::cli
