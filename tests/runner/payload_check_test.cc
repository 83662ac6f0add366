// The payload check before running (runner/payload_check.h): the static torques that hold the
// target at the scenario's reach against the arm's limits, on the verdict matrix's scenarios,
// whose episodes say what the check foretells.
#include "runner/payload_check.h"

#include <gtest/gtest.h>

#include "scenario/scenario.h"

namespace graspsim::runner {
namespace {

std::vector<std::string> warningsOf(const std::string& verdict) {
  return payloadWarnings(scenario::loadScenario("tests/fixtures/verdicts/" + verdict + ".yaml"));
}

TEST(PayloadCheckTest, ATargetBeyondThePayloadAtItsReachWarnsWithTheFigures) {
  const std::vector<std::string> w = warningsOf("overloaded");  // 40 kg: every episode ends overloaded
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("overloaded.yaml:26:11: warning: target 'can' of up to 40.00 kg"), std::string::npos) << w[0];
  // A side grasp (the generator's for an upright can) puts the load's lever at the wrist.
  EXPECT_NE(w[0].find("held in a side grasp 0.56 m from the robot's base"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("0.15 m up, needs "), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("at joint 'wrist_1_joint' (limit 28.0 N*m)"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("such episodes end overloaded"), std::string::npos) << w[0];
}

TEST(PayloadCheckTest, ATargetTheArmCanHoldDoesNotWarnWhateverTheGraspDoes) {
  EXPECT_TRUE(warningsOf("success").empty());
  EXPECT_TRUE(warningsOf("not_lifted").empty());  // 2 kg: the arm sags, and holds it
  EXPECT_TRUE(warningsOf("dropped").empty());     // 8 kg: the grasp cannot, the arm could
  EXPECT_TRUE(warningsOf("ik_failed").empty());   // out of reach: the episode's ik_failed says so
}

// Where the check draws the line, against what episodes do: with friction enough to hold it, a
// 10 kg can was lifted on seeds 1-3 and a 14 kg can ended overloaded on seed 3 (bench/RESULTS.md).
TEST(PayloadCheckTest, TheLineLiesBetweenWhatTheArmLiftedAndWhatOverloadedIt) {
  scenario::Scenario sc = scenario::loadScenario("tests/fixtures/verdicts/success.yaml");
  sc.objects[0].mass = common::Distribution::fixed(10.0);
  EXPECT_TRUE(payloadWarnings(sc).empty());
  sc.objects[0].mass = common::Distribution::fixed(14.0);
  EXPECT_EQ(payloadWarnings(sc).size(), 1u);
}

}  // namespace
}  // namespace graspsim::runner
