#include "results/merge.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "common/json_reader.h"
#include "results/compare.h"
#include "suite/seed_set.h"

namespace graspsim::results {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using suite::BatchEntry;
using suite::BatchInputs;
using suite::parseSeedSet;

// Where a merge stops: the message, exit 2.
struct MergeError {
  std::string message;
};

// What the shards read so far say together.
struct Merged {
  std::map<std::string, BatchEntry> entries;                      // by scenario: file, sha256, suite seeds
  std::map<std::string, std::string> first_dir;                   // scenario -> the DIR that named it first
  std::map<std::pair<std::string, uint64_t>, std::string> owner;  // episode -> its DIR
  Records records;
  std::string world_model;  // "perception" or "ground_truth" (--oracle), the same in every DIR
};

// A summary's scenarios into `m`: the same file and inputs as in the DIRs before, the union of
// their suite seeds.
void mergeScenarios(const std::string& dir, const std::string& first, const common::JsonReader& summary, Merged& m) {
  const std::string world = summary.objectOrEmpty("provenance").text("world_model", "perception");
  if (m.world_model.empty()) m.world_model = world;
  if (world != m.world_model)
    throw MergeError{dir + ": error: its episodes' world model is " + world + ", that of " + first + " " +
                     m.world_model + "; merge only batches of one kind"};
  for (const common::JsonReader& s : summary.objects("scenarios")) {
    const std::string name = s.text("scenario");
    BatchEntry e{name, s.text("file", ""), s.text("sha256", ""), s.text("inputs_sha256", ""), {}, {}};
    try {
      e.seeds = parseSeedSet(s.text("suite_seeds", s.text("seeds", ""))).seeds;
    } catch (const std::invalid_argument& err) {
      s.fail("suite_seeds", err.what());
    }
    const auto [it, fresh] = m.entries.emplace(name, e);
    if (fresh) {
      m.first_dir[name] = dir;
      continue;
    }
    if (it->second.sha256 != e.sha256)
      throw MergeError{dir + ": error: scenario " + name + " ran from a different file than in " + m.first_dir[name] +
                       " (sha256 " + e.sha256.substr(0, 12) + " against " + it->second.sha256.substr(0, 12) + ")"};
    if (it->second.inputs_sha256 != e.inputs_sha256)
      throw MergeError{dir + ": error: scenario " + name + " read a different robot model or mesh than in " +
                       m.first_dir[name] + " (inputs_sha256 " + e.inputs_sha256.substr(0, 12) + " against " +
                       it->second.inputs_sha256.substr(0, 12) + ")"};
    std::vector<uint64_t> all = it->second.seeds;  // shards of one suite name the same suite seeds
    all.insert(all.end(), e.seeds.begin(), e.seeds.end());
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    it->second.seeds = std::move(all);
  }
}

// DIR/summary.json's scenarios into `m` (mergeScenarios).
void mergeSummary(const std::string& dir, const std::string& first, Merged& m) {
  const fs::path file = fs::path(dir) / "summary.json";
  std::ifstream in(file);
  if (!in) throw MergeError{file.string() + ": error: cannot read (not a batch directory?)"};
  json summary;
  try {
    summary = json::parse(in);
  } catch (const json::exception& e) {
    throw MergeError{file.string() + ": error: not JSON: " + e.what()};
  }
  try {
    mergeScenarios(dir, first, common::JsonReader(summary, file.string()), m);
  } catch (const common::JsonInputError& e) {
    throw MergeError{e.what()};
  }
}

// DIR's records into `m`, each record's directory made relative to `out`; an episode in two
// DIRs is an error.
void mergeRecords(const std::string& dir, const fs::path& out, Merged& m) {
  ResultSet set;
  try {
    set = loadResults(dir);
  } catch (const CompareInputError& err) {
    throw MergeError{err.what()};
  }
  const fs::path from = fs::absolute(dir);
  for (auto& [name, by_seed] : set.records) {
    for (auto& [seed, r] : by_seed) {
      const auto [it, fresh] = m.owner.emplace(std::pair{name, seed}, dir);
      if (!fresh)
        throw MergeError{"merge: error: " + name + " seed " + std::to_string(seed) + " is in both " + it->second +
                         " and " + dir + "; shards must not overlap"};
      r["dir"] = (from / r.value("dir", "")).lexically_relative(fs::absolute(out)).generic_string();
      m.records[{name, seed}] = std::move(r);
    }
  }
}

}  // namespace

int runMerge(const std::vector<std::string>& dirs, const std::string& out_dir, bool allow_missing,
             const OutputFiles& files, bool quiet) {
  const fs::path out(out_dir);
  try {
    if (dirs.empty()) throw MergeError{"merge: error: no batch directory given"};
    if (fs::exists(out / "episodes.jsonl"))
      throw MergeError{(out / "episodes.jsonl").string() + ": error: the directory holds a batch's results already; " +
                       "merge into a new --out"};
    Merged m;
    for (const std::string& dir : dirs) {
      mergeSummary(dir, dirs.front(), m);
      mergeRecords(dir, out, m);
    }
    BatchInputs inputs;
    std::size_t missing = 0;
    std::string missing_list;
    for (auto& [name, e] : m.entries) {
      for (uint64_t seed : e.seeds) {
        if (m.records.count({name, seed})) continue;
        if (++missing <= 10) missing_list += " " + name + "#" + std::to_string(seed);
      }
      inputs.entries.push_back(e);
    }
    if (missing > 0 && !allow_missing)
      throw MergeError{"merge: error: " + std::to_string(missing) + " episodes of the suite are in no directory:" +
                       missing_list + (missing > 10 ? " ..." : "") + " (a shard that did not finish?); " +
                       "--allow-missing merges what is there"};
    if (missing > 0 && !quiet) std::cerr << "merge: " << missing << " episodes of the suite are missing:" << missing_list << "\n";
    fs::create_directories(out);
    {
      std::ofstream log(out / "episodes.jsonl");
      for (const auto& [k, r] : m.records) log << r.dump() << "\n";
      if (!log) throw MergeError{(out / "episodes.jsonl").string() + ": error: cannot write"};
    }
    RunInfo run;
    run.merged_from = dirs;
    run.workers = 0;
    run.oracle = m.world_model == "ground_truth";
    const json summary = writeResults(inputs, m.records, run, out, files);
    if (!quiet) std::cout << summaryTable(summary) << "-> " << (out / "summary.json").string() << "\n";
    return 0;
  } catch (const MergeError& e) {
    std::cerr << e.message << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << out.string() << ": error: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace graspsim::results
