// The registry on its own: the built-in names, fresh instances, and the names it refuses.
#include <graspsim/registry.h>

#include <gtest/gtest.h>

#include <string>

#include "extensions/registry_impl.h"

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

}  // namespace
}  // namespace graspsim
