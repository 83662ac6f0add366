// runner/extensions: an episode's detector and grasp generator through the registry, with
// stand-in generators (fixed candidate lists) so that every answer is known.
#include "runner/extensions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <graspsim/registry.h>

#include "sim/test_scenes.h"
#include "support/grasp_request.h"

namespace graspsim::runner {
namespace {

// Answers what it was built with, or throws.
class Fixed : public GraspGenerator {
 public:
  explicit Fixed(std::vector<GraspCandidate> answer, bool throws = false) : answer_(std::move(answer)), throws_(throws) {}
  std::vector<GraspCandidate> generate(const GraspRequest&) override {
    note("a note");
    if (throws_) throw std::runtime_error("the network is not loaded");
    return answer_;
  }

 private:
  std::vector<GraspCandidate> answer_;
  bool throws_;
};

GraspCandidate candidate(double score, double x) {
  GraspCandidate g;
  g.pose.translation() = Eigen::Vector3d(x, 0.1, 0.2);
  g.pose.linear() = Eigen::AngleAxisd(x, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  g.width = 0.06;
  g.score = score;
  return g;
}

void registerOnce(const std::string& name, std::vector<GraspCandidate> answer, bool throws = false) {
  if (registry().has(ExtensionKind::kGraspGenerator, name)) return;
  registry().addGraspGenerator(name, [answer, throws] { return std::make_unique<Fixed>(answer, throws); });
}

scenario::Scenario withGenerator(const std::string& name) {
  scenario::Scenario s = sim::testing::basicScenario();
  s.perception.grasp_generator = name;
  s.perception.grasp_generator_loc = {"mine.yaml", 7, 20};
  return s;
}

using Request = graspsim::testing::EmptyGraspRequest;

TEST(EpisodeExtensionsTest, TheBestTwentyFourByScoreStableWithTheCandidatesWidths) {
  std::vector<GraspCandidate> answer;
  for (int i = 0; i < 40; ++i) answer.push_back(candidate(i % 5 == 0 ? 0.5 : 0.1 + 0.01 * i, 0.01 * i));
  registerOnce("test.forty", answer);
  EpisodeExtensions ext(withGenerator("test.forty"));
  std::vector<std::string> notes;
  const std::vector<planner::stages::GraspOption> grasps = ext.grasps(Request().get(), notes);
  ASSERT_EQ(grasps.size(), kMaxGrasps);
  EXPECT_EQ(notes, std::vector<std::string>{"a note"});
  // The eight at 0.5 first in the order given (0, 5, ..., 35), then the rest by falling score.
  for (std::size_t k = 0; k < 8; ++k) {
    EXPECT_NEAR(grasps[k].X_WT.translation().x(), 0.05 * static_cast<double>(k), 1e-12) << k;
  }
  for (std::size_t i = 1; i < grasps.size(); ++i) {
    EXPECT_LE(grasps[i].score, grasps[i - 1].score) << i;
  }
  EXPECT_NEAR(grasps[8].score, 0.49, 1e-12);
  for (const auto& g : grasps) {
    EXPECT_EQ(g.width, 0.06);
  }
  EXPECT_TRUE(grasps[3].X_WT.isApprox(answer[15].pose));
}

TEST(EpisodeExtensionsTest, AThrowingGeneratorIsAPluginFailureThatKeepsItsMessage) {
  registerOnce("test.throws", {}, true);
  EpisodeExtensions ext(withGenerator("test.throws"));
  std::vector<std::string> notes;
  try {
    ext.grasps(Request().get(), notes);
    FAIL();
  } catch (const PluginFailure& e) {
    EXPECT_EQ(e.reason(), FailureReason::kGraspGeneratorError);
    EXPECT_EQ(std::string(e.what()), "the grasp generator 'test.throws' threw: the network is not loaded");
    EXPECT_EQ(layerOf(e.reason()), FailureLayer::kGrasp);
    EXPECT_STREQ(reasonName(e.reason()), "plugin_error");
  }
}

TEST(EpisodeExtensionsTest, AnswersThatAreNotValidAreRefusedNamingTheCandidateAndTheField) {
  GraspCandidate nan = candidate(0.5, 0.0);
  nan.pose.translation().x() = NAN;
  GraspCandidate sheared = candidate(0.5, 0.0);
  sheared.pose.linear()(0, 1) = 0.5;
  const std::vector<std::pair<GraspCandidate, std::string>> cases = {
      {nan, "candidate 1: its pose is not finite"},
      {sheared, "candidate 1: its pose's rotation is not a rotation"},
      {candidate(1.5, 0.0), "candidate 1: 'score' 1.5 is not in [0, 1]"},
      {candidate(NAN, 0.0), "candidate 1: 'score' nan is not in [0, 1]"},
  };
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const std::string name = "test.bad" + std::to_string(c);
    registerOnce(name, {candidate(0.9, 0.0), cases[c].first});
    EpisodeExtensions ext(withGenerator(name));
    std::vector<std::string> notes;
    try {
      ext.grasps(Request().get(), notes);
      ADD_FAILURE() << cases[c].second;
    } catch (const PluginFailure& e) {
      EXPECT_NE(std::string(e.what()).find(cases[c].second), std::string::npos) << e.what();
    }
  }
}

TEST(EpisodeExtensionsTest, DetectionsThatAreNotValidAreNamed) {
  Detections found;
  found.clusters = {{0, 1, 2}};
  Detection d;
  d.size = Eigen::Vector3d(0.06, 0.06, 0.1);
  d.cluster = 0;
  d.confidence = 0.8;
  found.objects = {d};
  EXPECT_EQ(invalidDetections(found, 3), "");
  EXPECT_EQ(invalidDetections(found, 2), "cluster 0: point 2 is not in the cloud of 2");
  found.objects[0].cluster = 3;
  EXPECT_EQ(invalidDetections(found, 3), "object 0: 'cluster' is 3, but there are 1 clusters");
  found.objects[0].cluster = 0;
  found.objects[0].size.y() = 0.05;
  EXPECT_EQ(invalidDetections(found, 3), "object 0: a cylinder's size must be its diameter twice, then its height");
  found.objects[0].size.y() = 0.06;
  found.objects[0].axes(2, 2) = -1;
  EXPECT_EQ(invalidDetections(found, 3), "object 0: 'axes' is not a rotation (orthonormal columns, right-handed)");
}

TEST(EpisodeExtensionsTest, AnUnregisteredNameIsAnErrorAtItsLine) {
  try {
    EpisodeExtensions ext(withGenerator("test.nobody"));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mine.yaml:7:20: error: 'perception.grasp_generator': no grasp generator is "
                                         "registered as 'test.nobody' (registered: builtin"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace graspsim::runner
