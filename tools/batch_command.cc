#include "tools/batch_command.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "batch/batch.h"
#include "batch/compare.h"
#include "batch/inputs.h"

namespace graspsim::runner {

int batchCommand(const BatchArgs& args) {
  std::vector<std::string> errors;
  if (args.workers && *args.workers < 1)
    errors.push_back("--workers: error: must be at least 1, got " + std::to_string(*args.workers));
  if (!(args.timeout_s > 0)) errors.push_back("--timeout-s: error: must be > 0, got " + std::to_string(args.timeout_s));
  const auto which = [&errors](const std::string& option, const std::string& value) {
    if (value == "all") return batch::Keep::kAll;
    if (value == "none") return batch::Keep::kNone;
    if (value != "failures") errors.push_back(option + ": error: must be one of: all, failures, none; got '" + value + "'");
    return batch::Keep::kFailures;
  };
  const batch::Keep keep = which("--keep", args.keep), record = which("--record", args.record);
  std::optional<batch::Shard> shard;
  if (args.shard) {
    try {
      shard = batch::parseShard(*args.shard);
    } catch (const std::invalid_argument& e) {
      errors.push_back(std::string("--shard: error: ") + e.what());
    }
  }
  batch::BatchInputs inputs;
  try {
    inputs = batch::loadBatchInputs(args.inputs, args.seeds, !args.oracle);
  } catch (const batch::BatchInputError& e) {
    errors.insert(errors.end(), e.errors().begin(), e.errors().end());
  }
  if (!errors.empty()) {
    for (const std::string& e : errors) std::cerr << e << "\n";
    return 2;
  }
  for (const std::string& n : inputs.notes) std::cerr << n << "\n";
  if (shard) inputs = batch::selectShard(inputs, *shard);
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
  return batch::runBatch(inputs, options);
}

int compareCommand(const CompareArgs& args) {
  std::vector<std::string> errors;
  if (!(args.alpha > 0 && args.alpha < 1)) errors.push_back("--alpha: error: must be in (0, 1), got " + std::to_string(args.alpha));
  if (args.max_drop && !(*args.max_drop >= 0 && *args.max_drop <= 1))
    errors.push_back("--max-drop: error: a fraction in [0, 1] (0.05 = 5 points), got " + std::to_string(*args.max_drop));
  batch::ResultSet baseline, candidate;
  for (const auto& [side, path] : {std::pair{&baseline, args.baseline}, std::pair{&candidate, args.candidate}}) {
    try {
      *side = batch::loadResults(path);
    } catch (const batch::CompareInputError& e) {
      errors.push_back(e.what());
    }
  }
  nlohmann::json comparison;
  if (errors.empty()) {
    try {
      comparison = batch::compareResults(baseline, candidate, {args.alpha, args.max_drop, args.exact});
    } catch (const batch::CompareInputError& e) {
      errors.push_back(e.what());
    }
  }
  if (!errors.empty()) {
    for (const std::string& e : errors) std::cerr << e << "\n";
    return 2;
  }
  const std::filesystem::path out = !args.out.empty()                            ? std::filesystem::path(args.out)
                                    : std::filesystem::is_directory(args.candidate) ? std::filesystem::path(args.candidate) / "compare.json"
                                                                                    : std::filesystem::path("compare.json");
  std::cout << batch::compareText(comparison);
  for (const auto& [file, text] : {std::pair{out.string(), comparison.dump(2) + "\n"},
                                   std::pair{args.junit, args.junit.empty() ? "" : batch::compareJunit(comparison)}}) {
    if (file.empty()) continue;
    std::ofstream f(file);
    f << text;
    if (!f) {
      std::cerr << file << ": error: cannot write\n";
      return 2;
    }
  }
  std::cout << "-> " << out.string() << "\n";
  return comparison["verdict"] == "regression" ? 1 : 0;
}

int mergeCommand(const MergeArgs& args) {
  return batch::runMerge(args.dirs, args.out, args.allow_missing, {args.junit, args.html, args.baseline}, args.quiet);
}

}  // namespace graspsim::runner
