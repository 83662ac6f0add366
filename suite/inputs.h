// What a batch runs: its arguments (scenario YAML files, or suite YAML files listing
// {scenario, seeds} entries) resolved into one validated list of scenarios with their seeds.
//
//   # suites/regression.yaml: paths relative to the suite file
//   - {scenario: ../scenarios/pick_cylinder.yaml, seeds: 1-200}
//   - {scenario: ../scenarios/clutter.yaml, seeds: "1-50,60"}
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace graspsim::suite {

struct BatchEntry {
  std::string name;             // the scenario's name (its results live in DIR/<name>/<seed>/)
  std::string file;             // absolute path
  std::string sha256;           // of the file's bytes, hex
  // Of everything an episode reads (inputsSha256): the scenario, the robot model's files, the
  // objects' meshes. A changed mesh or robot file changes this and not sha256.
  std::string inputs_sha256;
  std::vector<uint64_t> seeds;  // sorted, distinct: what this batch runs
  // The seeds of the whole suite when this batch is one shard of it (selectShard); else empty.
  std::vector<uint64_t> suite_seeds;
};

// The sha256 of the sha256s of the scenario file, then of each file of its robot model
// (robot_files::RobotFile::files), of each object's mesh files and of the files its grasp
// process names (perception.grasp_generator.process), in that order: only the bytes count,
// not where the files are, so a moved checkout keeps its identity. Throws robot_files::RobotFileError for a
// robot model that cannot be prepared, std::runtime_error for a file that cannot be read.
// `also`: the sha256s of files every episode runs besides (the --plugin files), after those; none
// leaves the hash as it was without them.
std::string inputsSha256(const std::string& scenario_file, const scenario::Scenario& scenario,
                         const std::vector<std::string>& also = {});

// Every error of every file, each "file:line:column: error: ...", and the notes (merged seeds).
class BatchInputError : public std::runtime_error {
 public:
  explicit BatchInputError(std::vector<std::string> errors);
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::vector<std::string> errors_;
};

struct BatchInputs {
  std::vector<BatchEntry> entries;  // sorted by name
  std::vector<std::string> notes;
};

// Loads and validates every argument before anything runs. `seeds` (the --seeds option) gives
// the seeds of scenario arguments and is required when there is one; suite entries give their
// own, and `seeds`, when given, keeps of each only the seeds it also lists (a short run of a
// suite: --seeds 1-10). The same scenario file named twice runs the union of its seeds (with a note); two files
// with the same scenario name are an error. When the episodes perceive (not --oracle), every
// scenario's target must be perceivable (scenario::targetPerceptionErrors). Throws BatchInputError
// with all errors.
//
// `extra`: what the layers above add: the errors of a loaded scenario this layer cannot judge (a
// detector or grasp generator nothing registered), its warnings (a target beyond the arm's
// payload), which join the notes, and the sha256s of the plugin files, which join every entry's
// inputs_sha256.
struct ExtraChecks {
  std::function<std::vector<std::string>(const scenario::Scenario&)> errors;
  std::function<std::vector<std::string>(const scenario::Scenario&)> warnings;
  std::vector<std::string> plugin_sha256s;
};
BatchInputs loadBatchInputs(const std::vector<std::string>& arguments, const std::optional<std::string>& seeds,
                            bool perceives = true, const ExtraChecks& extra = {});

// One of `count` disjoint parts of a batch: "i/N" with 0 <= i < N, as Slurm array task ids and
// Kubernetes completion indices count.
struct Shard {
  int index = 0, count = 1;
};

// Throws std::invalid_argument naming the problem ("3/2": the index must be below the count).
Shard parseShard(const std::string& text);

// The episodes of shard i of N: of the (scenario, seed) list in name and seed order, every one
// whose position is i modulo N. Shards are disjoint, together complete, and differ in size by
// at most one episode; each scenario's episodes spread over all shards. Entries left with no
// seed are dropped; each kept entry remembers the suite's seeds (suite_seeds).
BatchInputs selectShard(const BatchInputs& inputs, const Shard& shard);

}  // namespace graspsim::suite
