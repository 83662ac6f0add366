// What a batch runs: its arguments (scenario YAML files, or suite YAML files listing
// {scenario, seeds} entries) resolved into one validated list of scenarios with their seeds.
//
//   # suites/regression.yaml: paths relative to the suite file
//   - {scenario: ../scenarios/pick_cylinder.yaml, seeds: 1-200}
//   - {scenario: ../scenarios/clutter.yaml, seeds: "1-50,60"}
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/scenario.h"

namespace graspsim::batch {

struct BatchEntry {
  std::string name;             // the scenario's name (its results live in DIR/<name>/<seed>/)
  std::string file;             // absolute path
  std::string sha256;           // of the file's bytes, hex
  std::vector<uint64_t> seeds;  // sorted, distinct
};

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
// own. The same scenario file named twice runs the union of its seeds (with a note); two files
// with the same scenario name are an error. Throws BatchInputError with all errors.
BatchInputs loadBatchInputs(const std::vector<std::string>& arguments, const std::optional<std::string>& seeds);

// SHA-256 of a file's bytes as 64 hex digits (OpenSSL); throws std::runtime_error naming the
// file when it cannot be read.
std::string sha256OfFile(const std::string& path);

}  // namespace graspsim::batch
