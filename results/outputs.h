// What a batch or a merge writes beside its episodes.jsonl: summary.json, the HTML report, and
// when asked the JUnit and baseline files.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "results/summary.h"
#include "suite/inputs.h"

namespace graspsim::results {

struct OutputFiles {
  std::string junit;     // JUnit XML, or empty
  std::string html;      // the HTML report; empty: DIR/report.html
  std::string baseline;  // a baseline file for `graspsim compare`, or empty
};

// Writes DIR/summary.json, the HTML report, and the JUnit and baseline files when asked, each
// whole or not at all; returns the summary. Throws std::runtime_error naming a file it cannot
// write.
nlohmann::json writeResults(const suite::BatchInputs& inputs, const Records& records, const RunInfo& run,
                            const std::filesystem::path& out, const OutputFiles& files);

}  // namespace graspsim::results
