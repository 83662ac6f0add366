// What a batch's records say: the statistics, compare, the summary, the report and baselines.
// The batch as a user runs it, with real episodes in worker processes, is tests/cli/batch_cli_test.cc.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "results/compare.h"
#include "results/merge.h"
#include "results/report.h"
#include "results/stats.h"
#include "results/summary.h"
#include "suite/inputs.h"
#include "support/files.h"

namespace graspsim::results {
namespace {

namespace fs = std::filesystem;
using suite::BatchInputs;

// Against the closed form at z = 1.96 (values from the formula worked by hand and by R's
// prop.test without continuity correction).
TEST(StatsTest, WilsonIntervalMatchesKnownValues) {
  const auto [lo, hi] = wilsonInterval(5, 10);
  EXPECT_NEAR(lo, 0.2366, 1e-4);
  EXPECT_NEAR(hi, 0.7634, 1e-4);
  const auto [lo0, hi0] = wilsonInterval(0, 10);
  EXPECT_EQ(lo0, 0.0);
  EXPECT_NEAR(hi0, 0.2775, 1e-4);
  const auto [lo1, hi1] = wilsonInterval(10, 10);
  EXPECT_NEAR(lo1, 0.7225, 1e-4);
  EXPECT_EQ(hi1, 1.0);
  EXPECT_EQ(wilsonInterval(0, 0), (std::pair<double, double>{0.0, 1.0}));
  EXPECT_EQ(quantile({3, 1, 2, 4}, 0.5), 2.0);
  EXPECT_EQ(quantile({3, 1, 2, 4}, 0.95), 4.0);
}

// Against published values: Newcombe's worked examples (1998), a paired table from Fagerland
// et al., the tea-tasting table of Fisher's test, and binomial tails worked by hand.
TEST(StatsTest, PairedAndUnpairedTestsMatchPublishedValues) {
  EXPECT_DOUBLE_EQ(mcnemarExact(5, 0), 2 * std::pow(0.5, 5));
  EXPECT_NEAR(mcnemarExact(2, 10), 2 * 79.0 / 4096, 1e-12);  // P(X <= 2) of Bin(12, 1/2) is 79/4096
  EXPECT_EQ(mcnemarExact(0, 0), 1.0);
  EXPECT_EQ(mcnemarExact(7, 7), 1.0);
  EXPECT_NEAR(fisherExact(3, 1, 1, 3), 0.4857, 1e-4);
  EXPECT_NEAR(fisherExact(10, 0, 0, 10), 1.0825e-5, 1e-8);  // 2 / C(20, 10)
  // Cavo et al. 2012 in Fagerland, Lydersen and Laake, "Statistical analysis of contingency
  // tables" (2017), chapter 8: D = -0.0621, 95% -0.1186 to -0.0046.
  const auto [pl, pu] = newcombePaired(59, 6, 16, 80);
  EXPECT_NEAR(pl, -0.1186, 1e-4);
  EXPECT_NEAR(pu, -0.0046, 1e-4);
  const auto [il, iu] = newcombeIndependent(56, 70, 48, 80);  // D = 0.2
  EXPECT_NEAR(il, 0.0524, 1e-4);
  EXPECT_NEAR(iu, 0.3339, 1e-4);
  const auto [el, eu] = newcombeIndependent(9, 10, 3, 10);  // D = 0.6
  EXPECT_NEAR(el, 0.1705, 1e-4);
  EXPECT_NEAR(eu, 0.8090, 1e-4);
}

// A side of a comparison, made by hand: `outcomes` per seed, 's' success, 'd' dropped.
ResultSet sideOf(const std::string& name, uint64_t first_seed, const std::string& outcomes, double wall_s = 1.0) {
  ResultSet set;
  set.source = name;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const bool ok = outcomes[i] == 's';
    const uint64_t seed = first_seed + i;
    set.records["pick"][seed] = {{"scenario", "pick"},
                                 {"seed", seed},
                                 {"success", ok},
                                 {"outcome", ok ? "success" : "dropped"},
                                 {"failure", ok ? nlohmann::json() : nlohmann::json{{"layer", "physics"},
                                                                                   {"reason", "dropped"},
                                                                                   {"stage", "hold"}}},
                                 {"wall_time_s", wall_s}};
  }
  set.file["pick"] = "/s/pick.yaml";
  return set;
}

TEST(CompareTest, EightRegressedSeedsAndNoneFixedIsARegressionWithTheSeedsListed) {
  const ResultSet base = sideOf("base", 1, std::string(20, 's'));
  const ResultSet cand = sideOf("cand", 1, "ssdsdsddsssdsdsdsdss");  // 8 drops
  const nlohmann::json c = compareResults(base, cand, {});
  EXPECT_EQ(c["verdict"], "regression");
  const nlohmann::json& s = c["scenarios"][0];
  EXPECT_EQ(s["paired"]["regressed"], 8);
  EXPECT_EQ(s["paired"]["fixed"], 0);
  EXPECT_EQ(s["paired"]["both_succeed"], 12);
  EXPECT_DOUBLE_EQ(s["p_value"].get<double>(), 2 * std::pow(0.5, 8));
  EXPECT_DOUBLE_EQ(s["difference"].get<double>(), -0.4);
  EXPECT_LT(s["newcombe95"][1].get<double>(), 0.0);
  ASSERT_EQ(s["regressed_seeds"].size(), 8u);
  EXPECT_EQ(s["regressed_seeds"][0]["seed"], 3);
  EXPECT_EQ(s["regressed_seeds"][0]["rerun"], "graspsim run /s/pick.yaml --seed 3 --explain");
  EXPECT_EQ(s["regressed_seeds"][0]["cause"]["reason"], "dropped");
  EXPECT_NE(compareJunit(c).find("<failure type=\"regression\""), std::string::npos);
}

TEST(CompareTest, TheSameResultsPassAndDiscordantPairsBothWaysAreNotARegression) {
  const ResultSet base = sideOf("base", 1, "ssssdsssssssdsssssss");
  EXPECT_EQ(compareResults(base, base, {})["verdict"], "pass");
  const ResultSet swapped = sideOf("cand", 1, "ssssssssdssssssssdss");  // 2 regressed, 2 fixed
  const nlohmann::json c = compareResults(base, swapped, {});
  EXPECT_EQ(c["verdict"], "pass");
  EXPECT_EQ(c["scenarios"][0]["p_value"], 1.0);
  // --max-drop gates on the size of the drop alone: 1 of 20 (5 points) is more than 4.
  const ResultSet one_worse = sideOf("cand", 1, "ssssdsssssssdssdssss");
  EXPECT_EQ(compareResults(base, one_worse, {0.05, 0.04})["verdict"], "regression");
  EXPECT_EQ(compareResults(base, one_worse, {0.05, 0.06})["verdict"], "pass");
}

// A changed scenario file, or the same file reading a changed mesh or robot model, is a warning
// that the same seed may be a different scene; a baseline without inputs_sha256 gives none.
TEST(CompareTest, ChangedInputsWarnThatASeedMayBeADifferentScene) {
  ResultSet base = sideOf("base", 1, std::string(10, 's')), cand = sideOf("cand", 1, std::string(10, 's'));
  const auto warnings = [&] { return compareResults(base, cand, {})["scenarios"][0]["warnings"].dump(); };
  base.sha256["pick"] = cand.sha256["pick"] = std::string(64, 'a');
  base.inputs_sha256["pick"] = std::string(64, 'b');
  EXPECT_EQ(warnings(), "[]");  // an old baseline
  cand.inputs_sha256["pick"] = std::string(64, 'c');
  EXPECT_NE(warnings().find("a file the episodes read (the robot model, an object's mesh or a --plugin file) differs"),
            std::string::npos)
      << warnings();
  cand.sha256["pick"] = std::string(64, 'd');
  EXPECT_NE(warnings().find("the scenario file differs from the baseline's"), std::string::npos) << warnings();
  EXPECT_EQ(warnings().find("a file the scenario reads"), std::string::npos) << "one warning, the scenario's";
  EXPECT_EQ(compareResults(base, cand, {})["verdict"], "pass");
}

TEST(CompareTest, DisjointSeedsAreComparedUnpairedAndSlowerEpisodesWarn) {
  const ResultSet base = sideOf("base", 1, std::string(30, 's'));
  const ResultSet cand = sideOf("cand", 101, "sdsdsdsdsdsdsdsdsdsdsdsdsdsdsd", 2.0);
  const nlohmann::json c = compareResults(base, cand, {});
  const nlohmann::json& s = c["scenarios"][0];
  EXPECT_NE(s["test"].get<std::string>().find("unpaired: Fisher"), std::string::npos);
  EXPECT_NEAR(s["p_value"].get<double>(), fisherExact(15, 15, 30, 0), 1e-12);
  EXPECT_EQ(c["verdict"], "regression");
  EXPECT_EQ(s["seeds_only_in_baseline"], 30);
  const ResultSet slow = sideOf("slow", 1, std::string(30, 's'), 1.5);
  const nlohmann::json t = compareResults(base, slow, {});
  EXPECT_EQ(t["verdict"], "pass");  // time is a warning, not a failure
  ASSERT_EQ(t["scenarios"][0]["warnings"].size(), 1u);
  EXPECT_NE(t["scenarios"][0]["warnings"][0].get<std::string>().find("+50%"), std::string::npos);
}

// --exact, the quick gate's: any outcome that changed fails, a fix as much as a regression and
// one failure for another; so does a seed or scenario the baseline has no record of.
TEST(CompareTest, ExactFailsOnEveryChangedOutcomeEitherWayAndOnWhatTheBaselineLacks) {
  const ResultSet base = sideOf("base", 1, "ssssdsssss");
  CompareOptions exact;
  exact.exact = true;
  EXPECT_EQ(compareResults(base, base, exact)["verdict"], "pass");
  EXPECT_EQ(compareResults(base, base, exact)["scenarios"][0]["changed_seeds"].size(), 0u);

  const ResultSet fixed = sideOf("cand", 1, "ssssssssss");  // seed 5 now succeeds
  EXPECT_EQ(compareResults(base, fixed, {})["verdict"], "pass");
  const nlohmann::json c = compareResults(base, fixed, exact);
  EXPECT_EQ(c["verdict"], "regression");
  ASSERT_EQ(c["scenarios"][0]["changed_seeds"].size(), 1u);
  EXPECT_EQ(c["scenarios"][0]["changed_seeds"][0]["seed"], 5);
  EXPECT_EQ(c["scenarios"][0]["changed_seeds"][0]["baseline_outcome"], "dropped");
  EXPECT_EQ(c["scenarios"][0]["changed_seeds"][0]["rerun"], "graspsim run /s/pick.yaml --seed 5 --explain");
  EXPECT_NE(compareText(c).find("seed 5: dropped -> success"), std::string::npos) << compareText(c);
  EXPECT_NE(compareJunit(c).find("seed 5: dropped -&gt; success"), std::string::npos) << compareJunit(c);

  ResultSet other_failure = base;  // seed 5 fails another way
  other_failure.records["pick"][5]["outcome"] = "slipped";
  const nlohmann::json o = compareResults(base, other_failure, exact);
  EXPECT_EQ(o["verdict"], "regression");
  EXPECT_EQ(o["scenarios"][0]["paired"]["regressed"], 0);
  ASSERT_EQ(o["scenarios"][0]["changed_seeds"].size(), 1u);
  EXPECT_EQ(o["scenarios"][0]["changed_seeds"][0]["candidate_outcome"], "slipped");

  // The baseline's first ten seeds against a candidate that ran one more, and a new scenario.
  ResultSet more = sideOf("cand", 1, "ssssdssssss");
  EXPECT_EQ(compareResults(base, more, {})["verdict"], "pass");
  EXPECT_EQ(compareResults(base, more, exact)["verdict"], "regression");
  EXPECT_NE(compareResults(base, more, exact)["scenarios"][0]["reasons"].dump().find(
                "1 seeds of the candidate are not in the baseline"),
            std::string::npos);
  ResultSet shorter = sideOf("cand", 1, "ssss");  // fewer seeds than the baseline: the quick gate
  EXPECT_EQ(compareResults(base, shorter, exact)["verdict"], "pass");
  shorter.records["new_scenario"] = shorter.records["pick"];
  const nlohmann::json n = compareResults(base, shorter, exact);
  EXPECT_EQ(n["verdict"], "regression");
  EXPECT_EQ(n["unchecked_scenarios"], nlohmann::json::array({"new_scenario"}));
  EXPECT_NE(compareJunit(n).find("name=\"new_scenario\">"), std::string::npos) << compareJunit(n);
  EXPECT_EQ(compareResults(base, shorter, {})["verdict"], "pass");
}

// Two scenarios' records, one with a failure whose name and message carry markup.
struct SmallBatch {
  BatchInputs inputs;
  Records records;
};

SmallBatch smallBatch() {
  using nlohmann::json;
  SmallBatch b;
  b.inputs.entries = {{"a<b>", "/s/a.yaml", std::string(64, 'a'), std::string(64, 'b'), {1, 2, 3}, {}},
                      {"c", "/s/c.yaml", "", "", {5}, {}}};
  const auto record = [](const std::string& name, uint64_t seed, bool ok, double plan_ms, double ik_ms) {
    return json{{"scenario", name},
                {"seed", seed},
                {"success", ok},
                {"outcome", ok ? "success" : "slipped"},
                {"failure", ok ? json() : json{{"layer", "physics"}, {"reason", "slipped"}, {"stage", "pick/lift"},
                                               {"message", "moved <script>alert(1)</script>"}}},
                {"wall_time_s", 1.0 + static_cast<double>(seed)},
                {"sim_time_s", 7.0},
                {"timings_ms", {{"plan", plan_ms}}},
                {"stage_ms", {{{"stage", "pick/z first"}, {"ms", ik_ms}}, {{"stage", "pick/a second"}, {"ms", 1.0}}}},
                {"dir", name + "/" + std::to_string(seed)}};
  };
  b.records[{"a<b>", 1}] = record("a<b>", 1, true, 10, 1);
  b.records[{"a<b>", 3}] = record("a<b>", 3, false, 30, 3);  // seed 2 did not run
  b.records[{"c", 5}] = record("c", 5, true, 50, 5);
  return b;
}

TEST(SummaryTest, PerScenarioStatisticsMediansAndWhatIsMissing) {
  const SmallBatch b = smallBatch();
  const nlohmann::json s = summarise(b.inputs, b.records, {2, 10.0, 3, "", {}, false});
  const nlohmann::json& a = s["scenarios"][0];
  EXPECT_EQ(a["n"], 2);
  EXPECT_EQ(a["successes"], 1);
  EXPECT_EQ(a["missing"], 1);
  EXPECT_EQ(a["seeds"], "1-3");
  EXPECT_EQ(a["outcomes"]["slipped"], 1);
  EXPECT_EQ(a["failure_layers"]["physics"], 1);
  EXPECT_EQ(a["compute_ms_p50"]["plan"], 10.0);  // nearest rank of {10, 30}
  ASSERT_EQ(a["stage_compute_ms_p50"].size(), 2u);
  EXPECT_EQ(a["stage_compute_ms_p50"][0]["stage"], "pick/z first");  // the tree's order, not sorted
  EXPECT_EQ(s["total"]["n"], 3);
  EXPECT_EQ(s["total"]["episodes_per_minute"], 18.0);
  EXPECT_EQ(s["provenance"]["workers"], 2);
  EXPECT_EQ(s["provenance"]["scenario_sha256"]["a<b>"], std::string(64, 'a'));
  EXPECT_NE(s["provenance"]["git_commit"], "");
  EXPECT_EQ(s["provenance"]["mujoco_version"].get<std::string>().rfind("2.", 0), 0u);
}

TEST(ReportTest, EscapesWhatEpisodesSayAndLinksRelativeToTheReport) {
  const SmallBatch b = smallBatch();
  const nlohmann::json s = summarise(b.inputs, b.records, {1, 1.0, 3, "", {}, false});
  const std::string html = htmlReport(s, b.records, "/data/batch", "/data/reports/r.html");
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_NE(html.find("moved &lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(html.find("a&lt;b&gt;"), std::string::npos);
  EXPECT_NE(html.find("href=\"../batch/a%3Cb%3E/3/\""), std::string::npos);
  EXPECT_NE(html.find("<h2>Failures (1)</h2>"), std::string::npos);
  EXPECT_NE(html.find("no image"), std::string::npos);  // no thumb.jpg in its directory
  EXPECT_NE(html.find("stage: pick/z first"), std::string::npos);
}

class BaselineTest : public graspsim::testing::TempDirTest {};

// A baseline file reads back as the batch it was made from, with the scenario file relative to
// the baseline's folder; a future format version and a file that is no baseline are refused.
TEST_F(BaselineTest, BaselineFilesReadBackAndBadOnesAreRefused) {
  const SmallBatch b = smallBatch();
  const nlohmann::json summary = summarise(b.inputs, b.records, {1, 1.0, 3, "", {}, false});
  std::vector<nlohmann::json> records;
  for (const auto& [k, r] : b.records) records.push_back(r);
  const std::string file = (dir_ / "baselines" / "base.json").string();
  fs::create_directories(dir_ / "baselines");
  const nlohmann::json baseline = baselineOf(summary, records, file);
  EXPECT_EQ(baseline["summary"]["scenarios"][0]["file"],
            fs::path("/s/a.yaml").lexically_relative(dir_ / "baselines").generic_string());
  std::ofstream(file) << baseline.dump();
  const ResultSet set = loadResults(file);
  ASSERT_EQ(set.records.size(), 2u);
  EXPECT_EQ(set.records.at("a<b>").size(), 2u);
  EXPECT_FALSE(set.records.at("a<b>").at(3)["success"].get<bool>());
  EXPECT_EQ(set.file.at("a<b>"), "/s/a.yaml");
  nlohmann::json future = baseline;
  future["version"] = 99;
  std::ofstream(dir_ / "future.json") << future.dump();
  EXPECT_THROW(loadResults((dir_ / "future.json").string()), CompareInputError);
  std::ofstream(dir_ / "other.json") << "{\"a\": 1}";
  EXPECT_THROW(loadResults((dir_ / "other.json").string()), CompareInputError);
  EXPECT_THROW(loadResults((dir_ / "nothing").string()), CompareInputError);
}

// A batch directory whose summary or records were damaged or written by something else: compare
// and merge refuse it naming the file, the line and the field, not with the JSON library's words
// (which once made compare exit 3, an internal error).
TEST_F(BaselineTest, DamagedBatchFilesAreRefusedNamingTheField) {
  const auto side = [&](const std::string& name, const std::string& summary, const std::string& records) {
    fs::create_directories(dir_ / name);
    std::ofstream(dir_ / name / "summary.json") << summary;
    std::ofstream(dir_ / name / "episodes.jsonl") << records;
    return (dir_ / name).string();
  };
  const auto refusal = [](const std::string& dir) -> std::string {
    try {
      loadResults(dir);
    } catch (const CompareInputError& e) {
      return e.what();
    }
    return "";
  };
  const std::string good = R"({"scenario": "pick", "seed": 7, "success": true, "outcome": "success"})";
  const std::string scenarios = side("scenarios", R"({"scenarios": 3})", good + "\n");
  EXPECT_EQ(refusal(scenarios), (dir_ / "scenarios" / "summary.json").string() +
                                    ": error: 'scenarios' must be a list of objects, got the number 3");
  const std::string bad_seed = R"({"scenario": "pick", "seed": "7"})";
  const std::string seed = side("seed", R"({"scenarios": []})", good + "\n" + bad_seed + "\n");
  EXPECT_EQ(refusal(seed), (dir_ / "seed" / "episodes.jsonl").string() +
                               ":2: error: 'seed' must be an unsigned integer, got the string \"7\"");
  const std::string success = side("success", R"({"scenarios": [{"scenario": "pick", "sha256": 5}]})", good + "\n");
  EXPECT_EQ(refusal(success), (dir_ / "success" / "summary.json").string() +
                                  ": error: 'scenarios[0].sha256' must be a string, got the number 5");
  EXPECT_EQ(runMerge({scenarios}, (dir_ / "merged").string(), false, {}, true), 2);
  EXPECT_EQ(runMerge({seed}, (dir_ / "merged").string(), false, {}, true), 2);
  EXPECT_FALSE(fs::exists(dir_ / "merged" / "summary.json"));
  // A baseline's episodes are named by their place in the file.
  std::ofstream(dir_ / "base.json") << R"({"format": "graspsim-baseline", "version": 1,
                                          "summary": {"scenarios": []}, "episodes": [)" +
                                           good + R"(, {"scenario": "pick", "seed": 8, "success": 1}]})";
  EXPECT_EQ(refusal((dir_ / "base.json").string()),
            (dir_ / "base.json").string() + ": error: 'episodes[1].success' must be true or false, got the number 1");
  std::ofstream(dir_ / "format.json") << R"({"format": 1})";
  EXPECT_EQ(refusal((dir_ / "format.json").string()),
            (dir_ / "format.json").string() + ": error: 'format' must be a string, got the number 1");
}

}  // namespace
}  // namespace graspsim::results
