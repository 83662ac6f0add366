// `graspsim merge`: shards of a suite (batch directories) as one batch.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "batch/batch.h"
#include "batch/compare.h"
#include "batch/seed_set.h"

namespace graspsim::batch {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Where a merge stops: the message, exit 2.
struct MergeError {
  std::string message;
};

}  // namespace

int runMerge(const std::vector<std::string>& dirs, const std::string& out_dir, bool allow_missing,
             const OutputFiles& files, bool quiet) {
  const fs::path out(out_dir);
  try {
    if (dirs.empty()) throw MergeError{"merge: error: no batch directory given"};
    if (fs::exists(out / "episodes.jsonl"))
      throw MergeError{(out / "episodes.jsonl").string() + ": error: the directory holds a batch's results already; " +
                       "merge into a new --out"};
    std::map<std::string, BatchEntry> entries;           // by scenario: file, sha256, suite seeds
    std::map<std::string, std::string> first_dir;        // scenario -> the DIR that named it first
    std::map<std::pair<std::string, uint64_t>, std::string> owner;  // episode -> its DIR
    Records records;
    std::string world_model;  // "perception" or "ground_truth" (--oracle), the same in every DIR
    for (const std::string& dir : dirs) {
      std::ifstream in(fs::path(dir) / "summary.json");
      if (!in) throw MergeError{(fs::path(dir) / "summary.json").string() + ": error: cannot read (not a batch directory?)"};
      json summary;
      try {
        summary = json::parse(in);
      } catch (const json::exception& e) {
        throw MergeError{(fs::path(dir) / "summary.json").string() + ": error: not JSON: " + e.what()};
      }
      const std::string world = summary.value("provenance", json::object()).value("world_model", "perception");
      if (world_model.empty()) world_model = world;
      if (world != world_model)
        throw MergeError{dir + ": error: its episodes' world model is " + world + ", that of " + dirs.front() + " " +
                         world_model + "; merge only batches of one kind"};
      for (const json& s : summary.value("scenarios", json::array())) {
        const std::string name = s.value("scenario", "");
        BatchEntry e{name, s.value("file", ""), s.value("sha256", ""), s.value("inputs_sha256", ""), {}, {}};
        try {
          e.seeds = parseSeedSet(s.value("suite_seeds", s.value("seeds", ""))).seeds;
        } catch (const std::invalid_argument& err) {
          throw MergeError{(fs::path(dir) / "summary.json").string() + ": error: scenario " + name + ": " + err.what()};
        }
        const auto [it, fresh] = entries.emplace(name, e);
        if (fresh) {
          first_dir[name] = dir;
          continue;
        }
        if (it->second.sha256 != e.sha256)
          throw MergeError{dir + ": error: scenario " + name + " ran from a different file than in " + first_dir[name] +
                           " (sha256 " + e.sha256.substr(0, 12) + " against " + it->second.sha256.substr(0, 12) + ")"};
        if (it->second.inputs_sha256 != e.inputs_sha256)
          throw MergeError{dir + ": error: scenario " + name + " read a different robot model or mesh than in " +
                           first_dir[name] + " (inputs_sha256 " + e.inputs_sha256.substr(0, 12) + " against " +
                           it->second.inputs_sha256.substr(0, 12) + ")"};
        std::vector<uint64_t> all = it->second.seeds;  // shards of one suite name the same suite seeds
        all.insert(all.end(), e.seeds.begin(), e.seeds.end());
        std::sort(all.begin(), all.end());
        all.erase(std::unique(all.begin(), all.end()), all.end());
        it->second.seeds = std::move(all);
      }
      ResultSet set;
      try {
        set = loadResults(dir);
      } catch (const CompareInputError& err) {
        throw MergeError{err.what()};
      }
      const fs::path from = fs::absolute(dir);
      for (auto& [name, by_seed] : set.records) {
        for (auto& [seed, r] : by_seed) {
          const auto [it, fresh] = owner.emplace(std::pair{name, seed}, dir);
          if (!fresh)
            throw MergeError{"merge: error: " + name + " seed " + std::to_string(seed) + " is in both " + it->second +
                             " and " + dir + "; shards must not overlap"};
          r["dir"] = (from / r.value("dir", "")).lexically_relative(fs::absolute(out)).generic_string();
          records[{name, seed}] = std::move(r);
        }
      }
    }
    BatchInputs inputs;
    std::size_t missing = 0;
    std::string missing_list;
    for (auto& [name, e] : entries) {
      for (uint64_t seed : e.seeds) {
        if (records.count({name, seed})) continue;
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
      for (const auto& [k, r] : records) log << r.dump() << "\n";
      if (!log) throw MergeError{(out / "episodes.jsonl").string() + ": error: cannot write"};
    }
    RunInfo run;
    run.merged_from = dirs;
    run.workers = 0;
    run.oracle = world_model == "ground_truth";
    const json summary = writeResults(inputs, records, run, out, files);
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

}  // namespace graspsim::batch
