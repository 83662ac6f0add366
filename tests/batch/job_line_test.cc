// The worker protocol's job line, read back as the batch writes it.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <string_view>

#include "batch/job_line.h"

namespace graspsim::batch {
namespace {

// The worker protocol reads back what the batch writes, paths with spaces included, and refuses
// a line that is not three fields with a decimal seed.
TEST(JobLineTest, ALineReadsBackAndAMalformedOneIsRefused) {
  const JobLine job{18446744073709551615ull, "/tmp/out dir/pick/7", "/s/pick cylinder.yaml"};
  const std::string line = formatJobLine(job);
  ASSERT_EQ(line.back(), '\n');
  const std::optional<JobLine> back = parseJobLine(std::string_view(line).substr(0, line.size() - 1));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->seed, job.seed);
  EXPECT_EQ(back->dir, job.dir);
  EXPECT_EQ(back->scenario, job.scenario);
  for (const char* bad : {"", "7", "7\t/d", "x\t/d\t/s.yaml", "7x\t/d\t/s.yaml", "-1\t/d\t/s.yaml",
                          "99999999999999999999\t/d\t/s.yaml"}) {
    EXPECT_FALSE(parseJobLine(bad)) << bad;
  }
}

}  // namespace
}  // namespace graspsim::batch
