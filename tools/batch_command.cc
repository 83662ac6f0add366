#include "tools/batch_command.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <thread>

#include "batch/batch.h"
#include "batch/inputs.h"

namespace graspsim::runner {

int batchCommand(const BatchArgs& args) {
  std::vector<std::string> errors;
  if (args.workers && *args.workers < 1)
    errors.push_back("--workers: error: must be at least 1, got " + std::to_string(*args.workers));
  if (!(args.timeout_s > 0)) errors.push_back("--timeout-s: error: must be > 0, got " + std::to_string(args.timeout_s));
  batch::Keep keep = batch::Keep::kFailures;
  if (args.keep == "all") {
    keep = batch::Keep::kAll;
  } else if (args.keep == "none") {
    keep = batch::Keep::kNone;
  } else if (args.keep != "failures") {
    errors.push_back("--keep: error: must be one of: all, failures, none; got '" + args.keep + "'");
  }
  batch::BatchInputs inputs;
  try {
    inputs = batch::loadBatchInputs(args.inputs, args.seeds);
  } catch (const batch::BatchInputError& e) {
    errors.insert(errors.end(), e.errors().begin(), e.errors().end());
  }
  if (!errors.empty()) {
    for (const std::string& e : errors) std::cerr << e << "\n";
    return 2;
  }
  for (const std::string& n : inputs.notes) std::cerr << n << "\n";
  batch::BatchOptions options;
  options.out = args.out;
  options.workers = args.workers.value_or(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  options.timeout_s = args.timeout_s;
  options.resume = args.resume;
  options.keep = keep;
  options.quiet = args.quiet;
  options.junit = args.junit;
  options.html = args.html;
  options.program = std::filesystem::read_symlink("/proc/self/exe").string();  // this graspsim
  return batch::runBatch(inputs, options);
}

}  // namespace graspsim::runner
