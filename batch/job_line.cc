#include "batch/job_line.h"

#include <charconv>

namespace graspsim::batch {

std::string formatJobLine(const JobLine& job) {
  return std::to_string(job.seed) + "\t" + job.dir + "\t" + job.scenario + "\n";
}

std::optional<JobLine> parseJobLine(std::string_view line) {
  const std::size_t a = line.find('\t');
  const std::size_t b = a == std::string_view::npos ? a : line.find('\t', a + 1);
  if (b == std::string_view::npos) return std::nullopt;
  JobLine job;
  const auto [end, ec] = std::from_chars(line.data(), line.data() + a, job.seed);
  if (ec != std::errc() || end != line.data() + a) return std::nullopt;
  job.dir = std::string(line.substr(a + 1, b - a - 1));
  job.scenario = std::string(line.substr(b + 1));
  return job;
}

}  // namespace graspsim::batch
