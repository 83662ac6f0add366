// The protocol between `graspsim batch` and its `graspsim worker` processes, declared once for
// both sides. The batch writes one job a line on the worker's stdin, "SEED<tab>DIR<tab>SCENARIO"
// (the episode's seed, the directory it runs into, the scenario file); the worker answers one
// line on its stdout per job: "done", or "error: WHY" (WHY also in DIR/stderr.txt).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace graspsim::batch {

struct JobLine {
  uint64_t seed = 0;
  std::string dir;       // the episode's directory
  std::string scenario;  // the scenario file
};

inline constexpr std::string_view kJobDone = "done";

// The line for `job`, with its newline. Paths must not hold a tab or a newline.
std::string formatJobLine(const JobLine& job);

// `line` without its newline; nullopt when it is not three tab-separated fields with a decimal
// seed.
std::optional<JobLine> parseJobLine(std::string_view line);

}  // namespace graspsim::batch
