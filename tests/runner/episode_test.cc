#include "runner/run_episode.h"

#include <gtest/gtest.h>

#include <random>

#include "mujoco_warnings.h"
#include "scenario/scenario.h"

namespace graspsim::runner {
namespace {

const scenario::Scenario& bundledScenario() {
  static const scenario::Scenario s = scenario::loadScenario("scenarios/pick_cylinder.yaml");
  return s;
}

TEST(GroundTruthEpisodeTest, SucceedsOnTwentySeedsAndHoldsWithoutSlip) {
  const scenario::Scenario& s = bundledScenario();
  int successes = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const EpisodeResult r = runEpisode(s, seed, {.capture = false, .world = WorldSource::kGroundTruth});
    EXPECT_TRUE(r.success()) << "seed " << seed << ": " << outcomeName(r.outcome()) << ": " << r.message();
    if (!r.success()) continue;
    ++successes;
    EXPECT_LE(r.metrics.at("hold_slip_m"), 0.005) << "seed " << seed;
    EXPECT_LE(r.metrics.at("max_slip_m"), s.success.max_slip) << "seed " << seed;
    EXPECT_GE(r.metrics.at("lift_height_m"), s.success.min_lift) << "seed " << seed;
    // The width the fingers stopped at is the can's diameter (ground truth) within 2 mm.
    const double diameter = 2 * scenario::sample(s, seed).objects[0].radius;
    EXPECT_NEAR(r.metrics.at("grip_width_m"), diameter, 2e-3) << "seed " << seed;
  }
  EXPECT_EQ(successes, 20);
}

// Fault injection: a NaN forced into the dynamics at a random control step of 20 episodes
// (MuJoCo computes a NaN qacc, warns and resets the state). Each ends diverged, in the physics
// layer, naming the step; none passes as a success on the reset state.
TEST(GroundTruthEpisodeTest, ANanInTheDynamicsIsDivergedNamingTheStep) {
  const scenario::Scenario& s = bundledScenario();
  std::mt19937_64 rng(2026);
  std::uniform_int_distribution<long> step(1, 6000);  // an episode runs about 7000 steps
  const testing::ExpectMujocoWarnings warnings;  // MuJoCo warns of the NaN qacc: it is announced
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const long at = step(rng);
    const EpisodeResult r =
        runEpisode(s, seed, {.capture = false, .world = WorldSource::kGroundTruth, .fault_nan_step = at});
    ASSERT_TRUE(r.failure) << "seed " << seed << " step " << at << ": a success";
    EXPECT_EQ(r.outcome(), EpisodeOutcome::kDiverged) << "seed " << seed << ": " << r.message();
    EXPECT_EQ(r.failure->layer(), FailureLayer::kPhysics);
    EXPECT_NE(r.message().find("simulation diverged in control step " + std::to_string(at) + ":"), std::string::npos)
        << r.message();
    EXPECT_NE(r.message().find("bad qacc"), std::string::npos) << r.message();
  }
  EXPECT_EQ(warnings.count(), 20);
}

TEST(GroundTruthEpisodeTest, SameSeedGivesBitIdenticalStateAndResult) {
  const scenario::Scenario& s = bundledScenario();
  const EpisodeResult a = runEpisode(s, 7, {.world = WorldSource::kGroundTruth});
  const EpisodeResult b = runEpisode(s, 7, {.world = WorldSource::kGroundTruth});
  ASSERT_FALSE(a.final_qpos.empty());
  EXPECT_EQ(a.final_qpos, b.final_qpos);  // exact, not approximate
  EXPECT_EQ(toJson(a, false).dump(), toJson(b, false).dump());
  EXPECT_EQ(a.frame.depth, b.frame.depth);
  EXPECT_EQ(a.frame.rgb, b.frame.rgb);
  const EpisodeResult c = runEpisode(s, 8, {.world = WorldSource::kGroundTruth});
  EXPECT_NE(a.final_qpos, c.final_qpos);
}

TEST(GroundTruthEpisodeTest, UnreachableTargetIsIkFailedNamingThePlan) {
  scenario::Scenario s = bundledScenario();
  // Move the table and the can 1.5 m away from the robot: out of the UR5e's 0.85 m reach.
  s.table.center_xy = {2.0, 0.0};
  s.objects[0].xy = {common::Distribution::fixed(2.0), common::Distribution::fixed(0.0)};
  const EpisodeResult r = runEpisode(s, 1, {.capture = false, .world = WorldSource::kGroundTruth});
  EXPECT_EQ(r.outcome(), EpisodeOutcome::kIkFailed) << r.message();
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->layer(), FailureLayer::kIk);
  EXPECT_EQ(r.failure->reason, FailureReason::kNoIkSolution);
  EXPECT_NE(r.failure->stage.find("grasp pose IK"), std::string::npos) << r.failure->stage;
  EXPECT_NE(r.failure->message.find("out of reach"), std::string::npos) << r.failure->message;
  EXPECT_EQ(toJson(r)["failure"]["layer"], "ik");
  EXPECT_EQ(r.sim_time_s, 0.0);
}

TEST(GroundTruthEpisodeTest, SimulatedTimeBudgetEndsTheEpisodeAsTimeoutInTheRunningStage) {
  scenario::Scenario s = bundledScenario();
  s.budgets.sim_time_s = 1.0;  // the move to the pre-grasp alone takes longer
  const EpisodeResult r = runEpisode(s, 2, {.capture = false, .world = WorldSource::kGroundTruth});
  EXPECT_EQ(r.outcome(), EpisodeOutcome::kTimeout);
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->reason, FailureReason::kSimTimeBudget);
  EXPECT_EQ(r.failure->layer(), FailureLayer::kBudget);
  EXPECT_NEAR(r.sim_time_s, 1.0, 0.002);
  ASSERT_FALSE(r.stages.empty());
  EXPECT_FALSE(r.stages.back().ok);
  // The stage is named by its path in the task tree: "pick/move to pre-grasp".
  EXPECT_EQ(r.failure->stage, "pick/" + r.stages.back().name);
  EXPECT_EQ(r.message().rfind(r.failure->stage + ": simulated time budget", 0), 0u) << r.message();
}

TEST(GroundTruthEpisodeTest, ResultJsonHasTheDocumentedFields) {
  const EpisodeResult r = runEpisode(bundledScenario(), 3, {.capture = false, .world = WorldSource::kGroundTruth});
  const nlohmann::json j = toJson(r);
  for (const char* key :
       {"scenario", "seed", "outcome", "success", "sim_time_s", "wall_time_s", "timings_ms", "metrics", "stages"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["seed"], 3);
  EXPECT_TRUE(j["timings_ms"].contains("control"));
  EXPECT_GT(j["timings_ms"]["total"].get<double>(), 0.0);
  EXPECT_TRUE(j["failure"].is_null());
  EXPECT_TRUE(j["metrics"].contains("lift_height_m"));
  EXPECT_FALSE(toJson(r, false).contains("wall_time_s"));
}

}  // namespace
}  // namespace graspsim::runner
