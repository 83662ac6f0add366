// What a batch runs: seed sets, shards, scenario and suite arguments, the identity of their
// inputs, and the bundled suites with their baseline.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "common/sha256.h"
#include "results/compare.h"
#include "suite/inputs.h"
#include "suite/seed_set.h"
#include "support/files.h"

namespace graspsim::suite {
namespace {

namespace fs = std::filesystem;
using results::loadResults;
using results::ResultSet;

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

TEST(ShardTest, MalformedShardsAreErrors) {
  for (const char* bad : {"3/2", "2/2", "a/b", "1", "-1/2", "0/0", "1/", "/4"}) {
    EXPECT_THROW(parseShard(bad), std::invalid_argument) << bad;
  }
  EXPECT_EQ(parseShard("3/4").index, 3);
  EXPECT_EQ(parseShard("3/4").count, 4);
}

// Shards are disjoint, together complete, balanced within one episode, and each remembers the
// suite's seeds.
TEST(ShardTest, ShardsPartitionTheEpisodesEvenly) {
  BatchInputs in;
  in.entries = {{"a", "/a.yaml", "", "", parseSeedSet("1-7").seeds, {}},
                {"b", "/b.yaml", "", "", parseSeedSet("1-3,10").seeds, {}},
                {"c", "/c.yaml", "", "", {42}, {}}};
  for (int count : {1, 2, 3, 4, 5, 13, 20}) {
    std::set<std::pair<std::string, uint64_t>> seen;
    std::size_t smallest = 1000, largest = 0;
    for (int i = 0; i < count; ++i) {
      const BatchInputs shard = selectShard(in, {i, count});
      std::size_t size = 0;
      for (const BatchEntry& e : shard.entries) {
        EXPECT_FALSE(e.seeds.empty());
        EXPECT_EQ(e.suite_seeds, e.name == "a" ? in.entries[0].seeds : e.name == "b" ? in.entries[1].seeds
                                                                                      : in.entries[2].seeds);
        for (uint64_t seed : e.seeds) EXPECT_TRUE(seen.insert({e.name, seed}).second) << e.name << seed;
        size += e.seeds.size();
      }
      smallest = std::min(smallest, size);
      largest = std::max(largest, size);
    }
    EXPECT_EQ(seen.size(), 12u) << count;
    EXPECT_LE(largest - smallest, 1u) << count;
  }
}

class InputsTest : public graspsim::testing::TempDirTest {};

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
  EXPECT_EQ(in.entries[1].sha256, common::sha256OfFile(scenarios + "/pick_cylinder.yaml"));
  EXPECT_FALSE(in.notes.empty());
}

// A batch's identity covers what its episodes read: an edited mesh changes inputs_sha256 (and
// not the scenario's sha256); the same files in another folder give the same identity.
TEST_F(InputsTest, InputsHashCoversTheMeshesAndTheRobotModelNotWhereTheyAre) {
  std::ifstream in("scenarios/pick_bottle.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto replace = [&text](const std::string& from, const std::string& to) {
    ASSERT_NE(text.find(from), std::string::npos) << from;
    text.replace(text.find(from), from.size(), to);
  };
  replace("../models/ur5e_gripper.xml", fs::absolute("models/ur5e_gripper.xml").string());
  replace("../models/objects/bottle.obj", "bottle.obj");
  const auto inputsOf = [&](const fs::path& folder) {
    fs::create_directories(folder);
    std::ofstream(folder / "pick_bottle.yaml") << text;
    if (!fs::exists(folder / "bottle.obj")) fs::copy_file("models/objects/bottle.obj", folder / "bottle.obj");
    const BatchInputs inputs = loadBatchInputs({(folder / "pick_bottle.yaml").string()}, std::string("1"));
    EXPECT_EQ(inputs.entries.size(), 1u);
    return inputs.entries.at(0);
  };
  const BatchEntry a = inputsOf(dir_ / "a"), b = inputsOf(dir_ / "b");
  EXPECT_EQ(a.inputs_sha256.size(), 64u);
  EXPECT_NE(a.inputs_sha256, a.sha256);
  EXPECT_EQ(a.inputs_sha256, b.inputs_sha256);
  {
    std::ofstream(dir_ / "b" / "bottle.obj", std::ios::app) << "# edited\n";
  }
  const BatchEntry edited = inputsOf(dir_ / "b");
  EXPECT_EQ(edited.sha256, a.sha256);
  EXPECT_NE(edited.inputs_sha256, a.inputs_sha256);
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

// The bundled suites: the full one runs every scenario of scenarios/, the quick gate the first
// ten seeds of each of its entries; every bundled baseline is of the full suite as the tree has
// it (the same files and seeds), names files that exist from its own folder, and was made by a
// build of a committed tree.
TEST(BundledSuitesTest, TheSuiteCoversEveryScenarioAndTheBaselineIsOfThisTree) {
  const BatchInputs full = loadBatchInputs({"suites/regression.yaml"}, std::nullopt);
  const BatchInputs quick = loadBatchInputs({"suites/quick.yaml"}, std::nullopt);
  std::set<std::string> bundled, in_suite;
  for (const auto& f : fs::directory_iterator("scenarios"))
    if (f.path().extension() == ".yaml") bundled.insert(fs::canonical(f.path()).string());
  for (const BatchEntry& e : full.entries) in_suite.insert(fs::canonical(e.file).string());
  EXPECT_EQ(in_suite, bundled);
  ASSERT_EQ(quick.entries.size(), full.entries.size());
  for (std::size_t i = 0; i < full.entries.size(); ++i) {
    EXPECT_EQ(quick.entries[i].file, full.entries[i].file);
    const std::vector<uint64_t> first_ten(full.entries[i].seeds.begin(), full.entries[i].seeds.begin() + 10);
    EXPECT_EQ(quick.entries[i].seeds, first_ten) << quick.entries[i].name;
  }

  int baselines = 0;
  for (const auto& f : fs::directory_iterator("suites/baselines")) {
    ++baselines;
    const ResultSet b = loadResults(f.path().string());
    std::ifstream in(f.path());
    const std::string commit = nlohmann::json::parse(in)["summary"]["provenance"]["git_commit"];
    EXPECT_EQ(commit.find("dirty"), std::string::npos) << f.path() << ": made by a build of an uncommitted tree";
    ASSERT_EQ(b.records.size(), full.entries.size()) << f.path();
    for (const BatchEntry& e : full.entries) {
      ASSERT_TRUE(b.records.count(e.name)) << f.path() << " lacks " << e.name;
      EXPECT_TRUE(fs::exists(b.file.at(e.name))) << f.path() << ": " << b.file.at(e.name);
      EXPECT_EQ(fs::canonical(b.file.at(e.name)), fs::canonical(e.file)) << e.name;
      EXPECT_EQ(b.sha256.at(e.name), e.sha256) << e.name << ": the scenario changed; regenerate the baseline";
      EXPECT_EQ(b.inputs_sha256.at(e.name), e.inputs_sha256) << e.name << ": a file it reads changed";
      std::vector<uint64_t> seeds;
      for (const auto& [seed, r] : b.records.at(e.name)) seeds.push_back(seed);
      EXPECT_EQ(seeds, e.seeds) << e.name;
    }
  }
  EXPECT_EQ(baselines, 1);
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
}  // namespace graspsim::suite
