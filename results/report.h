// The batch's HTML report: one self-contained file (inline CSS and SVG, thumbnails as data
// URIs; no script, no network) with per-scenario success rates and their Wilson intervals,
// outcome and failure-layer bars, a wall-time histogram, per-stage compute medians and a table
// of failures with the thumbnail of each one's first capture and its overlay, the cause and a
// link to the episode's directory.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "results/summary.h"

namespace graspsim::results {

// `summary` is summarise()'s; `batch_dir` holds the episodes' directories (the records' "dir"
// are relative to it); `report_file` is where the HTML goes, so that its links are relative to
// it and the report can be moved together with the batch directory.
std::string htmlReport(const nlohmann::json& summary, const Records& records, const std::filesystem::path& batch_dir,
                       const std::filesystem::path& report_file);

}  // namespace graspsim::results
