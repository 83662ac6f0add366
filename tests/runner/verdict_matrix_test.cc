// The verdict matrix: for every outcome an episode can have, a scenario made to produce it
// (tests/fixtures/verdicts/OUTCOME.yaml, each file says how), run on three seeds; each must end in
// exactly its outcome and layer. `diverged` is the success scenario with a NaN force injected
// (EpisodeOptions::fault_nan_step); `plugin_error` runs the command line with the test plugin.
// bench/RESULTS.md records the matrix.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <unistd.h>
#include <string>

#include "runner/overload.h"
#include "runner/run_episode.h"
#include "scenario/scenario.h"
#include "mujoco_warnings.h"
#include "support/cli_run.h"

namespace graspsim::runner {
namespace {

namespace fs = std::filesystem;

struct Verdict {
  EpisodeOutcome outcome;
  const char* layer;  // "" for success
};

void PrintTo(const Verdict& v, std::ostream* os) { *os << outcomeName(v.outcome); }

const std::vector<Verdict>& matrix() {
  static const std::vector<Verdict> rows = {
      {EpisodeOutcome::kSuccess, ""},
      {EpisodeOutcome::kPerceptionMiss, "perception"},
      {EpisodeOutcome::kNoGrasp, "grasp"},
      {EpisodeOutcome::kIkFailed, "ik"},
      {EpisodeOutcome::kPlanningFailed, "planning"},
      {EpisodeOutcome::kCollision, "control"},
      {EpisodeOutcome::kOverloaded, "control"},
      {EpisodeOutcome::kMissedGrasp, "physics"},
      {EpisodeOutcome::kSlipped, "physics"},
      {EpisodeOutcome::kNotLifted, "physics"},
      {EpisodeOutcome::kDropped, "physics"},
      {EpisodeOutcome::kPlaceFailed, "physics"},
      {EpisodeOutcome::kDiverged, "physics"},
      {EpisodeOutcome::kTimeout, "budget"},
      {EpisodeOutcome::kPluginError, "grasp"},
  };
  return rows;
}

constexpr uint64_t kSeeds[] = {1, 2, 3};

std::string fixture(const std::string& outcome) { return "tests/fixtures/verdicts/" + outcome + ".yaml"; }

std::string describe(const std::string& outcome, const std::string& layer, const std::string& message) {
  return outcome + (layer.empty() ? "" : " (" + layer + ")") + ": " + message;
}

TEST(VerdictMatrixTest, EveryOutcomeHasItsRowAndItsScenario) {
  std::set<EpisodeOutcome> covered;
  for (const Verdict& v : matrix()) {
    EXPECT_TRUE(covered.insert(v.outcome).second) << outcomeName(v.outcome) << " twice";
    const std::string name = v.outcome == EpisodeOutcome::kDiverged ? "success" : outcomeName(v.outcome);
    EXPECT_TRUE(fs::exists(fixture(name))) << fixture(name);
  }
  for (const auto& [outcome, name] : kOutcomeNames) EXPECT_TRUE(covered.count(outcome)) << name;
  // And no scenario is left over from an outcome that is gone.
  for (const fs::directory_entry& e : fs::directory_iterator("tests/fixtures/verdicts")) {
    const std::string stem = e.path().stem().string();
    EXPECT_TRUE(common::valueOf(kOutcomeNames, stem).has_value()) << e.path();
  }
}

class VerdictMatrix : public ::testing::TestWithParam<Verdict> {};

TEST_P(VerdictMatrix, ItsScenarioEndsInExactlyItsOutcomeAndLayer) {
  const Verdict v = GetParam();
  const std::string expected = outcomeName(v.outcome);
  const bool diverged = v.outcome == EpisodeOutcome::kDiverged;
  const scenario::Scenario sc = scenario::loadScenario(fixture(diverged ? "success" : expected));
  std::optional<testing::ExpectMujocoWarnings> warnings;  // the divergence's own
  if (diverged) warnings.emplace();
  for (uint64_t seed : kSeeds) {
    EpisodeOptions options{.capture = false};
    if (diverged) options.fault_nan_step = 1500;  // mid-way to the pre-grasp
    const EpisodeResult r = runEpisode(sc, seed, options);
    const std::string layer = r.failure ? layerName(r.failure->layer()) : "";
    EXPECT_EQ(describe(outcomeName(r.outcome()), layer, r.message()), describe(expected, v.layer, r.message()))
        << "seed " << seed;
    // One attempt, one story: every attempt has its metrics, and the episode's are those of the
    // attempt it reports (the first failed grasp when the retries ended otherwise).
    ASSERT_FALSE(r.attempts.empty());
    for (const nlohmann::json& a : r.attempts) EXPECT_TRUE(a.contains("metrics")) << a.dump();
    const bool blamed_first = r.message().find("; the retries ended ") != std::string::npos;
    const nlohmann::json& reported = blamed_first ? r.attempts.front() : r.attempts.back();
    EXPECT_EQ(nlohmann::json(r.metrics), reported["metrics"]) << "seed " << seed << ": " << r.attempts.dump();
    if (v.outcome == EpisodeOutcome::kOverloaded) {
      EXPECT_EQ(r.attempts.size(), 1u) << "an overload is not retried: the load is the same";
      EXPECT_GT(r.metrics.at("tcp_lag_m"), OverloadWatch::kTcpLag);
      EXPECT_GT(std::abs(r.metrics.at("overload_torque_nm")), r.metrics.at("overload_limit_nm"));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Outcomes, VerdictMatrix,
                         ::testing::ValuesIn([] {
                           std::vector<Verdict> in_process;
                           for (const Verdict& v : matrix())
                             if (v.outcome != EpisodeOutcome::kPluginError) in_process.push_back(v);
                           return in_process;
                         }()),
                         [](const ::testing::TestParamInfo<Verdict>& info) {
                           return std::string(outcomeName(info.param.outcome));
                         });

// A plugin's grasp generator that throws, through `graspsim run --plugin`: the record says so.
TEST(VerdictMatrixTest, plugin_error) {
  const fs::path out = fs::temp_directory_path() / ("graspsim_verdict_plugin_" + std::to_string(::getpid()));
  for (uint64_t seed : kSeeds) {
    const testing::CliRun run = testing::runCli("run " + fixture("plugin_error") + " --plugin " GRASPSIM_TEST_PLUGIN +
                                                " --seed " + std::to_string(seed) + " --out " + out.string());
    EXPECT_EQ(run.exitCode(), 1) << run.output;
    std::ifstream in(out / "result.json");
    const nlohmann::json result = nlohmann::json::parse(in, nullptr, false);
    ASSERT_FALSE(result.is_discarded()) << run.output;
    EXPECT_EQ(result.value("outcome", ""), "plugin_error") << run.output;
    EXPECT_EQ(result["failure"].value("layer", ""), "grasp") << run.output;
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace graspsim::runner
