#include "sim/scenario.h"

#include <gtest/gtest.h>

namespace graspsim::sim {
namespace {

TEST(DistributionTest, UniformStaysInItsRange) {
  Distribution d{Distribution::Kind::kUniform, 0.025, 0.040, {}};
  std::mt19937_64 rng(7);
  for (int i = 0; i < 1000; ++i) {
    const double v = d.sample(rng);
    EXPECT_GE(v, 0.025);
    EXPECT_LT(v, 0.040);
  }
}

}  // namespace
}  // namespace graspsim::sim
