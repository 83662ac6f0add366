// The protocol between `graspsim batch` and its `graspsim worker` processes, declared once for
// both sides. The batch writes one job a line on the worker's stdin, "SEED<tab>DIR<tab>SCENARIO"
// (the episode's seed, the directory it runs into, the scenario file); the worker answers one
// line on its stdout per job: "done", or "error: WHY" (WHY also in DIR/stderr.txt). A worker
// past the episode timeout is sent kHungSignal: it writes the plugin whose code it was running
// (if any) to DIR/stderr.txt and dies; kHungGraceS later the batch kills it anyway.
#pragma once

#include <csignal>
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
inline constexpr int kHungSignal = SIGUSR1;
inline constexpr double kHungGraceS = 2.0;
// The line of DIR/stderr.txt that names the plugin a hung worker was running.
inline constexpr std::string_view kHungInPlugin = "graspsim: hung in plugin ";

// The line for `job`, with its newline. Paths must not hold a tab or a newline.
std::string formatJobLine(const JobLine& job);

// `line` without its newline; nullopt when it is not three tab-separated fields with a decimal
// seed.
std::optional<JobLine> parseJobLine(std::string_view line);

}  // namespace graspsim::batch
