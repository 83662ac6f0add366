#include "cli/compare_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "cli/errors.h"
#include "results/compare.h"

namespace graspsim::cli {

CLI::App* addCompareCommand(CLI::App& app, CompareArgs& args) {
  CLI::App* cmd =
      app.add_subcommand("compare",
                         "Did the candidate make grasping worse than the baseline? Per scenario, on the seeds\n"
                         "both ran: the paired table, the exact McNemar test, Wilson intervals of both rates and\n"
                         "the Newcombe interval of the difference; the regressed seeds with the command that\n"
                         "re-runs each. Writes compare.json.\n"
                         "Exit code: 0 pass, 1 regression, 2 bad input.");
  cmd->add_option("baseline", args.baseline, "Batch directory or baseline file")->required();
  cmd->add_option("candidate", args.candidate, "Batch directory or baseline file")->required();
  cmd->add_option("--alpha", args.alpha, "Significance of the test")->capture_default_str();
  cmd->add_option("--max-drop", args.max_drop, "Also a regression: a rate drop beyond this fraction (0.05 = 5 points)");
  cmd->add_flag("--exact", args.exact,
                "Also a regression: any seed whose outcome changed, either way, or that the baseline\n"
                "lacks (episodes are deterministic: the gate for a few seeds)");
  cmd->add_option("--junit", args.junit, "Also write JUnit XML: a testcase per scenario");
  cmd->add_option("--out", args.out, "compare.json (default: in CANDIDATE when it is a directory, else here)");
  return cmd;
}

int compareCommand(const CompareArgs& args) {
  std::vector<std::string> errors;
  if (!(args.alpha > 0 && args.alpha < 1))
    errors.push_back("--alpha: error: must be in (0, 1), got " + std::to_string(args.alpha));
  if (args.max_drop && !(*args.max_drop >= 0 && *args.max_drop <= 1))
    errors.push_back("--max-drop: error: a fraction in [0, 1] (0.05 = 5 points), got " +
                     std::to_string(*args.max_drop));
  results::ResultSet baseline, candidate;
  for (const auto& [side, path] : {std::pair{&baseline, args.baseline}, std::pair{&candidate, args.candidate}}) {
    try {
      *side = results::loadResults(path);
    } catch (const results::CompareInputError& e) {
      errors.push_back(e.what());
    }
  }
  nlohmann::json comparison;
  if (errors.empty()) {
    try {
      comparison = results::compareResults(baseline, candidate, {args.alpha, args.max_drop, args.exact});
    } catch (const results::CompareInputError& e) {
      errors.push_back(e.what());
    }
  }
  if (!errors.empty()) {
    for (const std::string& e : errors) std::cerr << e << "\n";
    return kExitBadInput;
  }
  const std::filesystem::path out = !args.out.empty() ? std::filesystem::path(args.out)
                                    : std::filesystem::is_directory(args.candidate)
                                        ? std::filesystem::path(args.candidate) / "compare.json"
                                        : std::filesystem::path("compare.json");
  std::cout << results::compareText(comparison);
  for (const auto& [file, text] : {std::pair{out.string(), comparison.dump(2) + "\n"},
                                   std::pair{args.junit, args.junit.empty() ? "" : results::compareJunit(comparison)}}) {
    if (file.empty()) continue;
    std::ofstream f(file);
    f << text;
    if (!f) {
      std::cerr << file << ": error: cannot write\n";
      return kExitBadInput;
    }
  }
  std::cout << "-> " << out.string() << "\n";
  return comparison["verdict"] == "regression" ? kExitFailed : kExitSuccess;
}

}  // namespace graspsim::cli
