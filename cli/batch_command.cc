#include "cli/batch_command.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include <graspsim/plugin.h>

#include "batch/batch.h"
#include "cli/errors.h"
#include "runner/extensions.h"
#include "suite/inputs.h"

namespace graspsim::cli {

CLI::App* addBatchCommand(CLI::App& app, BatchArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "batch",
      "Run many seeds of scenarios and suites on N worker processes, each running episode after\n"
      "episode (a crash or a hang ends only its own episode; a new worker takes its place).\n"
      "Appends DIR/episodes.jsonl as episodes end, writes DIR/summary.json (rates with Wilson\n"
      "intervals, sorted by scenario and seed) and DIR/<scenario>/<seed>/result.json.\n"
      "A crashed episode is 'crashed', one past --timeout-s 'hung'; the batch goes on.\n"
      "Exit code: 0 every episode ran (whatever its outcome), 2 bad input, 130 interrupted (143: SIGTERM).");
  cmd->add_option("inputs", args.inputs,
                  "Scenario YAML files, or suite YAML files: a list of {scenario: FILE, seeds: RANGES}")
      ->required();
  cmd->add_option("--seeds", args.seeds, "Seeds of the scenario arguments, like 1-200 or 1,5,9-12");
  cmd->add_option("--workers", args.workers, "Episodes at a time (default: the number of cores)");
  cmd->add_option("--out", args.out, "Batch directory")->capture_default_str();
  cmd->add_option("--timeout-s", args.timeout_s,
                  "Wall-clock limit of one episode, s; past it the "
                  "episode is killed and is 'hung'")
      ->capture_default_str();
  cmd->add_flag("--resume", args.resume, "Continue the batch in DIR: run only the episodes it lacks");
  cmd->add_option("--keep", args.keep, "Which episodes keep their images: all, failures or none")
      ->capture_default_str();
  cmd->add_option("--record", args.record,
                  "Which episodes keep a recording (see run --record) and, when they failed, a keyframe\n"
                  "sheet and a video for the report: all, failures or none")
      ->capture_default_str();
  cmd->add_option("--junit", args.junit, "Also write JUnit XML: a testsuite per scenario, a testcase per seed");
  cmd->add_option("--html", args.html, "The HTML report (default: DIR/report.html)");
  cmd->add_flag("--oracle", args.oracle, "Every episode as `graspsim run --oracle`: the planner is told the truth");
  cmd->add_option("--shard", args.shard,
                  "Run only shard I of N (0 <= I < N) of the episodes, for cluster arrays; "
                  "`graspsim merge` joins the shards");
  cmd->add_option("--write-baseline", args.baseline,
                  "Also write a baseline file of the results, for `graspsim compare`");
  cmd->add_flag("--quiet", args.quiet, "No progress lines, no final table");
  return cmd;
}

int batchCommand(const BatchArgs& args) {
  std::vector<std::string> errors;
  if (args.workers && *args.workers < 1)
    errors.push_back("--workers: error: must be at least 1, got " + std::to_string(*args.workers));
  if (!(args.timeout_s > 0)) errors.push_back("--timeout-s: error: must be > 0, got " + std::to_string(args.timeout_s));
  const auto which = [&errors](const std::string& option, const std::string& value) {
    if (value == "all") return batch::Keep::kAll;
    if (value == "none") return batch::Keep::kNone;
    if (value != "failures")
      errors.push_back(option + ": error: must be one of: all, failures, none; got '" + value + "'");
    return batch::Keep::kFailures;
  };
  const batch::Keep keep = which("--keep", args.keep), record = which("--record", args.record);
  std::optional<suite::Shard> shard;
  if (args.shard) {
    try {
      shard = suite::parseShard(*args.shard);
    } catch (const std::invalid_argument& e) {
      errors.push_back(std::string("--shard: error: ") + e.what());
    }
  }
  // The plugins are loaded (cli/program.cc): the scenarios' names are checked against the
  // registry, and each plugin file is part of every entry's inputs_sha256.
  suite::ExtraChecks extra;
  extra.errors = runner::extensionNameErrors;
  extra.warnings = payloadWarningsOf;
  nlohmann::json plugins = nlohmann::json::array();
  std::vector<std::string> plugin_files;
  for (const PluginInfo& p : loadedPlugins()) {
    extra.plugin_sha256s.push_back(p.sha256);
    plugin_files.push_back(p.file);
    plugins.push_back({{"file", p.file}, {"sha256", p.sha256}, {"built_against", p.built_against}, {"names", p.names}});
  }
  suite::BatchInputs inputs;
  try {
    inputs = suite::loadBatchInputs(args.inputs, args.seeds, !args.oracle, extra);
  } catch (const suite::BatchInputError& e) {
    errors.insert(errors.end(), e.errors().begin(), e.errors().end());
  }
  if (!errors.empty()) {
    for (const std::string& e : errors) std::cerr << e << "\n";
    return kExitBadInput;
  }
  for (const std::string& n : inputs.notes) std::cerr << n << "\n";
  if (shard) inputs = suite::selectShard(inputs, *shard);
  batch::BatchOptions options;
  options.out = args.out;
  options.workers = args.workers.value_or(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  options.timeout_s = args.timeout_s;
  options.resume = args.resume;
  options.keep = keep;
  options.record = record;
  options.quiet = args.quiet;
  options.files = {args.junit, args.html, args.baseline};
  options.oracle = args.oracle;
  if (shard) options.shard = std::to_string(shard->index) + "/" + std::to_string(shard->count);
  options.program = std::filesystem::read_symlink("/proc/self/exe").string();  // this graspsim
  options.plugin_files = std::move(plugin_files);
  options.plugins = std::move(plugins);
  return batch::runBatch(inputs, options);
}

}  // namespace graspsim::cli
