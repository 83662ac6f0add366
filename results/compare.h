// `graspsim compare BASELINE CANDIDATE`: did a change make grasping worse? Per scenario, on the
// seeds both sides ran, the paired table (both succeed, both fail, regressed, fixed), the exact
// McNemar test, each side's Wilson interval and the Newcombe interval of the difference; where
// the two share no seed, an unpaired test (Fisher's exact, Newcombe's independent interval).
// A side is a batch directory or a baseline file (writeBaseline).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

namespace graspsim::results {

// Bad input: a side that cannot be read, with the file (and line) in the message.
class CompareInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One side: per scenario, the records by seed, and the scenario file's sha256.
struct ResultSet {
  std::string source;  // the path given
  std::map<std::string, std::map<uint64_t, nlohmann::json>> records;
  std::map<std::string, std::string> sha256, inputs_sha256, file;  // inputs_sha256: "" in old files
};

// Reads a batch directory (summary.json and episodes.jsonl; a partial last line, a batch still
// running or killed, is left out) or a baseline file. Throws CompareInputError.
ResultSet loadResults(const std::string& path);

// The baseline file of a batch: format and version, its summary, and per seed the outcome,
// success, failure cause, sim and wall time. Scenario paths are written relative to the
// baseline's folder, so that the file means the same in any checkout.
nlohmann::json baselineOf(const nlohmann::json& summary, const std::vector<nlohmann::json>& records,
                          const std::string& baseline_file);

// A baseline as text for a repository: its summary indented, then one line per episode, so that a
// regenerated baseline diffs by seed.
std::string baselineText(const nlohmann::json& baseline);

struct CompareOptions {
  double alpha = 0.05;             // significance of the test, in (0, 1)
  std::optional<double> max_drop;  // a drop of the rate beyond this (a fraction) is a regression
  // Episodes are deterministic, so a gate on few seeds can ask for the same outcome on every one:
  // any seed whose outcome changed (in either direction), any seed or scenario of the candidate
  // the baseline has no record of, fails it.
  bool exact = false;
};

// compare.json: per scenario the tables, tests, intervals, verdict and the regressed seeds with
// the command that re-runs each (with `exact`, also the changed seeds); "verdict" is "pass" or
// "regression". Throws CompareInputError when the two sides have no scenario in common.
nlohmann::json compareResults(const ResultSet& baseline, const ResultSet& candidate, const CompareOptions& options);

std::string compareText(const nlohmann::json& comparison);   // what the console shows
std::string compareJunit(const nlohmann::json& comparison);  // a testcase per scenario

}  // namespace graspsim::results
