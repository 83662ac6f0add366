// The registry on its own: the built-in names, fresh instances, the names it refuses, and stage
// types with their declarations.
#include <graspsim/registry.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "extensions/registry_impl.h"
#include "scenario/stage_catalogue.h"

namespace graspsim {
namespace {

class Counting : public GraspGenerator {
 public:
  std::vector<GraspCandidate> generate(const GraspRequest&) override {
    ++calls_;
    return std::vector<GraspCandidate>(static_cast<std::size_t>(calls_));
  }

 private:
  int calls_ = 0;
};

TEST(RegistryTest, TheBuiltInsAreRegisteredByGraspsim) {
  EXPECT_TRUE(registry().has(ExtensionKind::kDetector, "ransac"));
  EXPECT_TRUE(registry().has(ExtensionKind::kGraspGenerator, "builtin"));
  EXPECT_FALSE(registry().has(ExtensionKind::kDetector, "builtin")) << "each kind has its own names";
  EXPECT_EQ(registry().origin(ExtensionKind::kDetector, "ransac"), "graspsim");
  EXPECT_NE(registry().makeDetector("ransac"), nullptr);
  EXPECT_NE(registry().makeGraspGenerator("builtin"), nullptr);
}

TEST(RegistryTest, EachMakeIsAFreshInstance) {
  registry().addGraspGenerator("test.counting", [] { return std::make_unique<Counting>(); });
  const std::vector<Detection> none;
  std::unique_ptr<GraspGenerator> a = registry().makeGraspGenerator("test.counting");
  std::unique_ptr<GraspGenerator> b = registry().makeGraspGenerator("test.counting");
  ASSERT_NE(a.get(), b.get());
  const Detection target;
  const Detections detections;
  const PointCloud cloud;
  const std::vector<CameraView> cameras;
  const TableView table;
  const std::vector<SceneObject> scene;
  const GripperView gripper;
  const GraspRequest request{target, 0,       detections, cloud, cameras, table,
                             scene,  gripper, Eigen::Isometry3d::Identity(), 0};
  EXPECT_EQ(a->generate(request).size(), 1u);
  EXPECT_EQ(a->generate(request).size(), 2u);
  EXPECT_EQ(b->generate(request).size(), 1u) << "the second instance shares nothing with the first";
}

TEST(RegistryTest, ANameTakenTwiceIsRefusedNamingBothOrigins) {
  extensions::startRegistering(registry(), "/plugins/libfirst.so");
  registry().addDetector("test.twice", [] { return registry().makeDetector("ransac"); });
  extensions::stopRegistering(registry());
  extensions::startRegistering(registry(), "/plugins/libsecond.so");
  try {
    registry().addDetector("test.twice", [] { return registry().makeDetector("ransac"); });
    FAIL() << "a second registration of a name was accepted";
  } catch (const RegistryError& e) {
    EXPECT_NE(std::string(e.what()).find("'test.twice' is registered twice: by /plugins/libfirst.so and by "
                                         "/plugins/libsecond.so"),
              std::string::npos)
        << e.what();
  }
  extensions::dropRegistering(registry());
  EXPECT_EQ(registry().origin(ExtensionKind::kDetector, "test.twice"), "/plugins/libfirst.so");
}

TEST(RegistryTest, BadNamesUnknownNamesAndEmptyFactoriesAreRefused) {
  EXPECT_THROW(registry().addDetector("Has Space", [] { return registry().makeDetector("ransac"); }), RegistryError);
  EXPECT_THROW(registry().addDetector("", [] { return registry().makeDetector("ransac"); }), RegistryError);
  EXPECT_THROW(registry().addGraspGenerator("test.empty", nullptr), RegistryError);
  try {
    registry().makeGraspGenerator("test.nobody");
    FAIL();
  } catch (const RegistryError& e) {
    EXPECT_NE(std::string(e.what()).find("no grasp generator is registered as 'test.nobody' (registered: builtin"),
              std::string::npos)
        << e.what();
  }
  registry().addGraspGenerator("test.null", [] { return std::unique_ptr<GraspGenerator>(); });
  EXPECT_THROW(registry().makeGraspGenerator("test.null"), RegistryError) << "a factory that makes nothing";
}

class Still : public PropagatingStage {
 public:
  std::vector<StageMotion> propagate(const StageState&, const StageTools&) override { return {}; }
};

class Spawner : public GeneratorStage {
 public:
  std::vector<SpawnedState> spawn(const StageTools&) override { return {}; }
};

TEST(RegistryTest, AStageTypeIsDeclaredToTheStageCatalogueAndMadeFromItsProperties) {
  extensions::startRegistering(registry(), "/plugins/libwave.so");
  double angle = 0;
  registry().addStage("test.wave",
                      {.role = StageRole::kPropagating,
                       .properties = {{.key = "angle", .min = 0, .max = 1, .required = true},
                                      {.key = "mode", .kind = StagePropertyRule::Kind::kChoice, .choices = {"a", "b"}}}},
                      [&](const StageProperties& p) {
                        angle = p.number("angle", -1);
                        return std::make_unique<Still>();
                      });
  extensions::stopRegistering(registry());
  EXPECT_TRUE(registry().has(ExtensionKind::kStage, "test.wave"));
  EXPECT_EQ(registry().origin(ExtensionKind::kStage, "test.wave"), "/plugins/libwave.so");
  const scenario::PluginStageType* declared = scenario::pluginStageType("test.wave");
  ASSERT_NE(declared, nullptr);
  EXPECT_EQ(declared->origin, "/plugins/libwave.so");
  ASSERT_EQ(declared->props.size(), 2u);
  EXPECT_EQ(declared->props[0].key, "angle");
  EXPECT_TRUE(declared->props[0].range.contains(1.0));
  EXPECT_FALSE(declared->props[0].range.contains(1.01));
  EXPECT_TRUE(declared->props[0].required);
  EXPECT_EQ(declared->props[1].kind, scenario::PropKind::kChoice);
  EXPECT_EQ(declared->props[1].choices, (std::vector<std::string_view>{"a", "b"}));
  const std::unique_ptr<Stage> made = registry().makeStage("test.wave", StageProperties({{"angle", 0.25}}));
  ASSERT_NE(made, nullptr);
  EXPECT_EQ(made->role(), StageRole::kPropagating);
  EXPECT_EQ(angle, 0.25) << "the factory saw the properties";

  registry().addStage("test.liar", {.role = StageRole::kPropagating},
                      [](const StageProperties&) { return std::make_unique<Spawner>(); });
  try {
    registry().makeStage("test.liar", {});
    FAIL() << "a stage of another role than declared was accepted";
  } catch (const RegistryError& e) {
    EXPECT_NE(std::string(e.what()).find("declared a propagating stage but made a generator one"), std::string::npos)
        << e.what();
  }
}

TEST(RegistryTest, DeclarationsThatAreNotValidAreRefusedNamingTheProperty) {
  using Kind = StagePropertyRule::Kind;
  const auto still = [](const StageProperties&) { return std::make_unique<Still>(); };
  const std::vector<std::pair<StageDeclaration, std::string>> cases = {
      {{.properties = {{.key = "Bad Key"}}}, "property 'Bad Key': a key is 1 to 64 characters"},
      {{.properties = {{.key = "timeout_s"}}}, "property 'timeout_s': every stage has it already"},
      {{.properties = {{.key = "children"}}}, "property 'children': every stage has it already"},
      {{.properties = {{.key = "a"}, {.key = "a"}}}, "property 'a' is declared twice"},
      {{.properties = {{.key = "c", .kind = Kind::kChoice}}}, "property 'c': a choice needs choices"},
      {{.properties = {{.key = "c", .kind = Kind::kChoice, .choices = {"x", "x"}}}}, "property 'c': the choice 'x' is given twice"},
      {{.properties = {{.key = "r", .min = 2, .max = 1}}}, "property 'r': its bounds"},
      {{.properties = {{.key = "r", .min = std::nan("")}}}, "property 'r': its bounds"},
  };
  for (const auto& [declaration, want] : cases) {
    try {
      registry().addStage("test.bad", declaration, still);
      FAIL() << want;
    } catch (const RegistryError& e) {
      EXPECT_NE(std::string(e.what()).find("stage type 'test.bad': " + want), std::string::npos) << e.what();
    }
    EXPECT_FALSE(registry().has(ExtensionKind::kStage, "test.bad")) << "nothing of a refused declaration stays";
    EXPECT_EQ(scenario::pluginStageType("test.bad"), nullptr);
  }
  try {
    registry().addStage("serial", {}, still);
    FAIL();
  } catch (const RegistryError& e) {
    EXPECT_NE(std::string(e.what()).find("'serial' is a built-in stage type"), std::string::npos) << e.what();
  }
  EXPECT_THROW(registry().addStage("test.nofactory", {}, nullptr), RegistryError);
}

TEST(RegistryTest, AFailedPluginsStageTypesLeaveTheCatalogue) {
  extensions::startRegistering(registry(), "/plugins/libfailed.so");
  registry().addStage("test.dropped", {}, [](const StageProperties&) { return std::make_unique<Still>(); });
  ASSERT_NE(scenario::pluginStageType("test.dropped"), nullptr);
  extensions::dropRegistering(registry());
  EXPECT_FALSE(registry().has(ExtensionKind::kStage, "test.dropped"));
  EXPECT_EQ(scenario::pluginStageType("test.dropped"), nullptr);
}

}  // namespace
}  // namespace graspsim
