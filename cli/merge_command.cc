#include "cli/merge_command.h"

#include "results/merge.h"

namespace graspsim::cli {

CLI::App* addMergeCommand(CLI::App& app, MergeArgs& args) {
  CLI::App* cmd =
      app.add_subcommand("merge",
                         "Join the shards of a suite (batch directories) into one batch: episodes.jsonl,\n"
                         "summary.json, report.html. Exit code: 0 merged; 2 an overlap, a changed scenario,\n"
                         "or missing episodes (unless --allow-missing).");
  cmd->add_option("dirs", args.dirs, "Batch directories")->required();
  cmd->add_option("--out", args.out, "The merged batch directory")->required();
  cmd->add_flag("--allow-missing", args.allow_missing, "Merge even when episodes of the suite are missing");
  cmd->add_option("--junit", args.junit, "Also write JUnit XML");
  cmd->add_option("--html", args.html, "The HTML report (default: OUT/report.html)");
  cmd->add_option("--write-baseline", args.baseline, "Also write a baseline file");
  cmd->add_flag("--quiet", args.quiet, "No final table");
  return cmd;
}

int mergeCommand(const MergeArgs& args) {
  return results::runMerge(args.dirs, args.out, args.allow_missing, {args.junit, args.html, args.baseline}, args.quiet);
}

}  // namespace graspsim::cli
