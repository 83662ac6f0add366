// Units of the batch runner: seed sets, the Wilson interval, inputs, the summary and the report. The batch as a user runs
// it, with real episodes in child processes, is tests/tools/batch_cli_test.cc.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "batch/inputs.h"
#include "batch/report.h"
#include "batch/seed_set.h"
#include "batch/stats.h"
#include "batch/summary.h"

namespace graspsim::batch {
namespace {

namespace fs = std::filesystem;

TEST(SeedSetTest, RangesAndListsAreSortedAndMerged) {
  const SeedSet s = parseSeedSet("9-12,1,5,10-13,5");
  EXPECT_EQ(s.seeds, (std::vector<uint64_t>{1, 5, 9, 10, 11, 12, 13}));
  ASSERT_EQ(s.notes.size(), 2u);
  EXPECT_EQ(s.notes[0], "seeds 10-12 are given twice; each runs once");
  EXPECT_EQ(s.notes[1], "seeds 5-5 are given twice; each runs once");
  EXPECT_EQ(parseSeedSet("7").seeds, (std::vector<uint64_t>{7}));
  EXPECT_EQ(parseSeedSet("1-200").seeds.size(), 200u);
}

TEST(SeedSetTest, MalformedSeedsAreErrorsNamingThePart) {
  const auto message = [](const std::string& text) {
    try {
      parseSeedSet(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("5-2"), "'5-2' runs backwards (write 2-5)");
  EXPECT_EQ(message("abc"), "'abc' is not a seed or a range of seeds (like 7 or 1-200)");
  EXPECT_EQ(message("1,,2"), "'' is not a seed or a range of seeds (like 7 or 1-200)");
  EXPECT_EQ(message("1-"), "'1-' is not a seed or a range of seeds (like 7 or 1-200)");
  EXPECT_EQ(message("-3"), "'-3' is not a seed or a range of seeds (like 7 or 1-200)");
  EXPECT_EQ(message(""), "the seed list is empty");
  EXPECT_EQ(message("1-2000000"), "'1-2000000' has more than 1000000 seeds");
}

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

class InputsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("graspsim_batch_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  fs::path dir_;
};

TEST_F(InputsTest, SuiteEntriesResolveRelativeToTheSuiteAndMergeTheSameScenario) {
  const std::string scenarios = fs::absolute("scenarios").string();
  const std::string suite = write("suite.yaml", "- {scenario: " + scenarios +
                                                    "/pick_cylinder.yaml, seeds: 1-3}\n"
                                                    "- {scenario: " +
                                                    scenarios +
                                                    "/clutter.yaml, seeds: '5,7'}\n"
                                                    "- {scenario: " +
                                                    scenarios + "/pick_cylinder.yaml, seeds: 3-4}\n");
  const BatchInputs in = loadBatchInputs({suite}, std::nullopt);
  ASSERT_EQ(in.entries.size(), 2u);
  EXPECT_EQ(in.entries[0].name, "clutter");  // sorted by name
  EXPECT_EQ(in.entries[0].seeds, (std::vector<uint64_t>{5, 7}));
  EXPECT_EQ(in.entries[1].name, "pick_cylinder");
  EXPECT_EQ(in.entries[1].seeds, (std::vector<uint64_t>{1, 2, 3, 4}));
  EXPECT_EQ(in.entries[1].sha256.size(), 64u);
  EXPECT_EQ(in.entries[1].sha256, sha256OfFile(scenarios + "/pick_cylinder.yaml"));
  EXPECT_FALSE(in.notes.empty());
}

TEST_F(InputsTest, EveryErrorOfEveryFileIsReportedTogether) {
  const std::string suite = write("suite.yaml",
                                  "- {scenario: nowhere.yaml, seeds: 1-3}\n"
                                  "- {scenario: " +
                                      fs::absolute("scenarios/clutter.yaml").string() +
                                      ", seeds: 5-2}\n"
                                      "- {scenario: x.yaml}\n");
  const std::string bad = write("bad.yaml", "name: bad\nrobot: {model: nothing.xml}\n");
  try {
    loadBatchInputs({suite, bad, (dir_ / "missing.yaml").string()}, std::string("1-2"));
    FAIL() << "no BatchInputError";
  } catch (const BatchInputError& e) {
    const std::string all = e.what();
    EXPECT_NE(all.find("suite.yaml:1:14: error: scenario file"), std::string::npos) << all;
    EXPECT_NE(all.find("'seeds' of suite entry [1]: '5-2' runs backwards"), std::string::npos) << all;
    EXPECT_NE(all.find("suite entry [2] must be a map {scenario: FILE, seeds: RANGES}"), std::string::npos) << all;
    EXPECT_NE(all.find("bad.yaml:"), std::string::npos) << all;  // the scenario's own errors
    EXPECT_NE(all.find("missing.yaml: error: no such file"), std::string::npos) << all;
  }
}

TEST(SeedSetTest, FormatIsTheShortestTextThatParsesBack) {
  EXPECT_EQ(formatSeedSet({1, 2, 3, 7, 9, 10}), "1-3,7,9-10");
  EXPECT_EQ(formatSeedSet({5}), "5");
  EXPECT_EQ(formatSeedSet({}), "");
  const std::vector<uint64_t> seeds = parseSeedSet("4,1-2,8-11,13").seeds;
  EXPECT_EQ(parseSeedSet(formatSeedSet(seeds)).seeds, seeds);
}

// Two scenarios' records, one with a failure whose name and message carry markup.
struct SmallBatch {
  BatchInputs inputs;
  Records records;
};

SmallBatch smallBatch() {
  using nlohmann::json;
  SmallBatch b;
  b.inputs.entries = {{"a<b>", "/s/a.yaml", std::string(64, 'a'), {1, 2, 3}}, {"c", "/s/c.yaml", "", {5}}};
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
  const nlohmann::json s = summarise(b.inputs, b.records, {2, 10.0, 3});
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
  const nlohmann::json s = summarise(b.inputs, b.records, {1, 1.0, 3});
  const std::string html = htmlReport(s, b.records, "/data/batch", "/data/reports/r.html");
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_NE(html.find("moved &lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(html.find("a&lt;b&gt;"), std::string::npos);
  EXPECT_NE(html.find("href=\"../batch/a%3Cb%3E/3/\""), std::string::npos);
  EXPECT_NE(html.find("<h2>Failures (1)</h2>"), std::string::npos);
  EXPECT_NE(html.find("no image"), std::string::npos);  // no thumb.jpg in its directory
  EXPECT_NE(html.find("stage: pick/z first"), std::string::npos);
}

TEST_F(InputsTest, AScenarioArgumentNeedsSeeds) {
  try {
    loadBatchInputs({fs::absolute("scenarios/pick_cylinder.yaml").string()}, std::nullopt);
    FAIL() << "no BatchInputError";
  } catch (const BatchInputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs --seeds"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace graspsim::batch
