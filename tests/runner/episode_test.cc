#include "runner/episode.h"

#include <gtest/gtest.h>

#include "sim/scenario.h"

namespace graspsim::runner {
namespace {

const sim::Scenario& bundledScenario() {
  static const sim::Scenario s = sim::loadScenario("scenarios/pick_cylinder.yaml");
  return s;
}

TEST(OraclePickTest, SucceedsOnTwentySeedsAndHoldsWithoutSlip) {
  const sim::Scenario& s = bundledScenario();
  int successes = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const EpisodeResult r = runOraclePick(s, seed, {.capture = false});
    EXPECT_TRUE(r.success()) << "seed " << seed << ": " << outcomeName(r.outcome()) << ": " << r.message();
    if (!r.success()) continue;
    ++successes;
    EXPECT_LE(r.metrics.at("hold_slip_m"), 0.005) << "seed " << seed;
    EXPECT_LE(r.metrics.at("max_slip_m"), s.success.max_slip) << "seed " << seed;
    EXPECT_GE(r.metrics.at("lift_height_m"), s.success.min_lift) << "seed " << seed;
    // The width the fingers stopped at is the can's diameter (ground truth) within 2 mm.
    const double diameter = 2 * sim::sample(s, seed).objects[0].radius;
    EXPECT_NEAR(r.metrics.at("grip_width_m"), diameter, 2e-3) << "seed " << seed;
  }
  EXPECT_EQ(successes, 20);
}

TEST(OraclePickTest, SameSeedGivesBitIdenticalStateAndResult) {
  const sim::Scenario& s = bundledScenario();
  const EpisodeResult a = runOraclePick(s, 7);
  const EpisodeResult b = runOraclePick(s, 7);
  ASSERT_FALSE(a.final_qpos.empty());
  EXPECT_EQ(a.final_qpos, b.final_qpos);  // exact, not approximate
  EXPECT_EQ(toJson(a, false).dump(), toJson(b, false).dump());
  EXPECT_EQ(a.frame.depth, b.frame.depth);
  EXPECT_EQ(a.frame.rgb, b.frame.rgb);
  const EpisodeResult c = runOraclePick(s, 8);
  EXPECT_NE(a.final_qpos, c.final_qpos);
}

TEST(OraclePickTest, UnreachableTargetIsIkFailedNamingThePlan) {
  sim::Scenario s = bundledScenario();
  // Move the table and the can 1.5 m away from the robot: out of the UR5e's 0.85 m reach.
  s.table.center_xy = {2.0, 0.0};
  s.objects[0].xy = {sim::Distribution::fixed(2.0), sim::Distribution::fixed(0.0)};
  const EpisodeResult r = runOraclePick(s, 1, {.capture = false});
  EXPECT_EQ(r.outcome(), EpisodeOutcome::kIkFailed);
  EXPECT_EQ(r.message().rfind("plan: ", 0), 0u) << r.message();
  EXPECT_EQ(r.sim_time_s, 0.0);
}

TEST(OraclePickTest, SimulatedTimeBudgetEndsTheEpisodeAsTimeoutInTheRunningStage) {
  sim::Scenario s = bundledScenario();
  s.budgets.sim_time_s = 1.0;  // the move to the pre-grasp alone takes longer
  const EpisodeResult r = runOraclePick(s, 2, {.capture = false});
  EXPECT_EQ(r.outcome(), EpisodeOutcome::kTimeout);
  EXPECT_EQ(r.message().rfind("move_to_above_pregrasp: simulated time budget", 0), 0u) << r.message();
  EXPECT_NEAR(r.sim_time_s, 1.0, 0.002);
  ASSERT_FALSE(r.stages.empty());
  EXPECT_FALSE(r.stages.back().ok);
}

TEST(OraclePickTest, ResultJsonHasTheDocumentedFields) {
  const EpisodeResult r = runOraclePick(bundledScenario(), 3, {.capture = false});
  const nlohmann::json j = toJson(r);
  for (const char* key : {"scenario", "seed", "outcome", "success", "sim_time_s", "wall_time_s",
                          "timings_ms", "metrics", "stages"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["seed"], 3);
  EXPECT_TRUE(j["timings_ms"].contains("control"));
  EXPECT_TRUE(j["metrics"].contains("lift_height_m"));
  EXPECT_FALSE(toJson(r, false).contains("wall_time_s"));
}

}  // namespace
}  // namespace graspsim::runner
