// The public API as an outside program sees it: this test links libgraspsim (the shared library)
// and includes nothing but <graspsim/graspsim.h>. tests/install builds an outside project
// against an installed prefix.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <graspsim/graspsim.h>

#include "support/files.h"

namespace {

namespace fs = std::filesystem;

class ApiTest : public graspsim::testing::TempDirTest {};

// In the build tree the data directory is build/share/graspsim, beside build/lib, as it is
// PREFIX/share/graspsim beside PREFIX/lib when installed.
TEST_F(ApiTest, BundledScenariosAreFoundBesideTheLibrary) {
  const fs::path data = graspsim::dataDir();
  EXPECT_EQ(data.filename(), "graspsim");
  EXPECT_EQ(data.parent_path().filename(), "share");
  EXPECT_TRUE(fs::exists(data.parent_path().parent_path() / "lib" / "libgraspsim.so")) << data;
  const std::string file = graspsim::bundledScenario("pick_cylinder");
  EXPECT_EQ(fs::canonical(file), fs::canonical(fs::path(GRASPSIM_SOURCE_DIR) / "scenarios" / "pick_cylinder.yaml"));
  try {
    graspsim::bundledScenario("pick_teapot");
    FAIL() << "no InputError";
  } catch (const graspsim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no bundled scenario 'pick_teapot'; bundled are: "), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("clutter"), std::string::npos) << e.what();
  }
}

TEST_F(ApiTest, AScenarioThatDoesNotValidateThrowsEveryErrorWithItsLine) {
  std::string text = graspsim::testing::readText(graspsim::bundledScenario("pick_cylinder"));
  text += "\nnot_a_section: 1\n";
  const std::string file = write("bad.yaml", text);
  try {
    graspsim::loadScenario(file);
    FAIL() << "no InputError";
  } catch (const graspsim::InputError& e) {
    ASSERT_FALSE(e.errors().empty());
    EXPECT_EQ(e.errors()[0].rfind(file + ":", 0), 0u) << e.errors()[0];
    EXPECT_NE(std::string(e.what()).find("not_a_section"), std::string::npos) << e.what();
  }
  EXPECT_THROW(graspsim::loadScenario(dir_ / "missing.yaml"), graspsim::InputError);
}

// The episode through the API is `graspsim run`'s: judged, with its typed outcome, and its
// result.json written into out_dir byte for byte as toJson() says.
TEST_F(ApiTest, AnEpisodeIsJudgedAndWritesItsResult) {
  const graspsim::Scenario scenario = graspsim::loadScenario(graspsim::bundledScenario("pick_cylinder"));
  EXPECT_EQ(scenario.name(), "pick_cylinder");
  EXPECT_EQ(scenario.taskType(), "pick");
  graspsim::RunOptions options;
  options.oracle = true;
  options.out_dir = (dir_ / "seed1").string();
  options.images = false;
  const graspsim::EpisodeResult r = graspsim::runEpisode(scenario, 1, options);
  EXPECT_TRUE(r.success()) << r.message();
  EXPECT_STREQ(r.outcomeName(), "success");
  EXPECT_FALSE(r.failure);
  EXPECT_EQ(r.seed, 1u);
  EXPECT_GT(r.metrics.at("lift_height_m"), 0.1);
  EXPECT_GT(r.sim_time_s, 1.0);
  EXPECT_EQ(graspsim::testing::readText(dir_ / "seed1" / "result.json"), r.toJson());
  EXPECT_NE(r.toJson().find("\"outcome\": \"success\""), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "seed1" / "rgb.png"));  // images: false
  EXPECT_EQ(graspsim::outcomeName(graspsim::Outcome::kPlaceFailed), std::string("place_failed"));
}

// A failure is a result with its typed cause, not an exception: the table and the can moved 1.2 m
// further from the arm, beyond a UR5e's reach.
TEST_F(ApiTest, AFailedEpisodeNamesItsLayerAndStage) {
  std::string text = graspsim::testing::readText(graspsim::bundledScenario("pick_cylinder"));
  const std::string near = "[{uniform: [0.40, 0.60]}, {uniform: [-0.20, 0.20]}]";
  ASSERT_NE(text.find(near), std::string::npos);
  text.replace(text.find(near), near.size(), "[{uniform: [1.60, 1.80]}, {uniform: [-0.20, 0.20]}]");
  const std::string table = "center: [0.35, 0.0]";
  ASSERT_NE(text.find(table), std::string::npos);
  text.replace(text.find(table), table.size(), "center: [1.55, 0.0]");
  const std::string model = "../models/";  // relative to the scenario's folder
  ASSERT_NE(text.find(model), std::string::npos);
  text.replace(text.find(model), model.size(), graspsim::dataDir() + "/models/");
  const graspsim::Scenario far = graspsim::loadScenario(write("far.yaml", text));
  graspsim::RunOptions oracle;
  oracle.oracle = true;
  const graspsim::EpisodeResult r = graspsim::runEpisode(far, 1, oracle);
  EXPECT_FALSE(r.success());
  EXPECT_EQ(r.outcome, graspsim::Outcome::kIkFailed);
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->layer, "ik");
  EXPECT_EQ(r.failure->reason, "no_ik_solution");
  EXPECT_NE(r.failure->stage.find("grasp pose IK"), std::string::npos) << r.failure->stage;
  EXPECT_EQ(r.message(), r.failure->message);
}

// A plugin loaded by a program: its generator is the scenario's, its failures typed; a file that
// is not a plugin is an InputError naming it.
TEST_F(ApiTest, APluginLoadedByAProgramServesItsScenariosAndItsFailuresAreTyped) {
  try {
    graspsim::loadPlugin(write("text.so", "text"));
    FAIL() << "no InputError";
  } catch (const graspsim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("text.so: error: cannot load it as a shared library"), std::string::npos)
        << e.what();
  }
  std::string text = graspsim::testing::readText(graspsim::bundledScenario("pick_cylinder"));
  text.replace(text.find("../models/"), 10, graspsim::dataDir() + "/models/");
  const std::string file = write("mine.yaml", text + "\nperception:\n  grasp_generator: test_throws\n");
  EXPECT_THROW(graspsim::loadScenario(file), graspsim::InputError) << "before the plugin, nothing registered it";

  const graspsim::PluginInfo& info = graspsim::loadPlugin(GRASPSIM_TEST_PLUGIN);
  EXPECT_EQ(info.built_against, GRASPSIM_VERSION_STRING);
  EXPECT_EQ(info.sha256.size(), 64u);
  EXPECT_EQ(&graspsim::loadPlugin(GRASPSIM_TEST_PLUGIN), &info) << "loaded once";
  EXPECT_EQ(graspsim::loadedPlugins().size(), 1u);
  EXPECT_EQ(graspsim::registry().origin(graspsim::ExtensionKind::kGraspGenerator, "test_throws"), info.file);
  const graspsim::EpisodeResult r = graspsim::runEpisode(graspsim::loadScenario(file), 1);
  EXPECT_EQ(r.outcome, graspsim::Outcome::kPluginError);
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->layer, "grasp");
  EXPECT_EQ(r.failure->reason, "plugin_error");
  EXPECT_NE(r.message().find("threw: the model file grasps.onnx is missing"), std::string::npos) << r.message();

  // A program adds the plugin's observer to a bundled scenario; a name nothing registered is
  // an InputError.
  const graspsim::Scenario bundled = graspsim::loadScenario(graspsim::bundledScenario("pick_cylinder"));
  graspsim::RunOptions options;
  options.observers = {"test_tcp_speed"};
  const graspsim::EpisodeResult observed = graspsim::runEpisode(bundled, 1, options);
  EXPECT_TRUE(observed.success()) << observed.message();
  ASSERT_EQ(observed.plugins.count("test_tcp_speed"), 1u);
  EXPECT_GT(observed.plugins.at("test_tcp_speed").at("max_tcp_speed_mps"), 0.05);
  EXPECT_NE(observed.toJson().find("\"plugins\""), std::string::npos);
  options.observers = {"nobody"};
  EXPECT_THROW(graspsim::runEpisode(bundled, 1, options), graspsim::InputError);
}

}  // namespace
