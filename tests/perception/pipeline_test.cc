#include "perception/pipeline.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

#include "perception/pcd_io.h"
#include "synthetic_scene.h"

namespace graspsim::perception {
namespace {

const char* kMugPcd = "../shared/data/table_scene_mug_stereo_textured.pcd";

double angleDeg(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return std::acos(std::min(1.0f, std::abs(a.normalized().dot(b.normalized())))) * 180 / std::numbers::pi;
}

TEST(Pipeline, RealMugMatchesPclReference) {
  if (!std::filesystem::exists(kMugPcd)) GTEST_SKIP() << "shared data file absent: " << kMugPcd;
  const PointCloud cloud = readPcd(kMugPcd);
  std::mt19937_64 rng(1);
  const PerceptionResult r = runPipeline(cloud, PipelineOptions{}, rng);
  ASSERT_TRUE(r.plane);
  EXPECT_LT(angleDeg(r.plane->normal, Eigen::Vector3f(0.016223f, -0.83761f, -0.546028f)), 2.0);
  EXPECT_NEAR(r.plane->d, 0.528923, 0.005);
  ASSERT_EQ(r.detections.size(), 1u);
  const Cylinder& mug = r.detections[0].cylinder;
  EXPECT_NEAR(mug.radius, 0.0387646, 0.0015);
  EXPECT_LT(angleDeg(mug.axis, Eigen::Vector3f(0.0229f, -0.8367f, -0.5471f)), 3.0);
  // PCL's axis passes through (0.0519707, 0.172656, 0.834861); ours must pass within 3 mm.
  const Eigen::Vector3f offset = mug.center - Eigen::Vector3f(0.0519707f, 0.172656f, 0.834861f);
  EXPECT_LT((offset - offset.dot(mug.axis) * mug.axis).norm(), 0.003);
  EXPECT_FALSE(r.grasps.candidates.empty());
}

TEST(Pipeline, SameSeedTwiceGivesIdenticalOutput) {
  testing::SceneSpec spec;
  spec.outlier_fraction = 0.2;
  const testing::Scene scene = testing::renderScene(spec);
  PipelineOptions options;
  options.viewpoint = scene.X_WC.translation().cast<float>();
  options.crop = Eigen::AlignedBox3f(Eigen::Vector3f(-1, -1, -0.1f), Eigen::Vector3f(1, 1, 1));
  std::mt19937_64 rng_a(99), rng_b(99);
  const PerceptionResult a = runPipeline(scene.cloud, options, rng_a);
  const PerceptionResult b = runPipeline(scene.cloud, options, rng_b);
  ASSERT_EQ(a.detections.size(), 1u);
  ASSERT_EQ(b.detections.size(), 1u);
  EXPECT_EQ(a.plane->inliers, b.plane->inliers);
  EXPECT_EQ(a.clusters, b.clusters);
  EXPECT_EQ(a.detections[0].cylinder.axis, b.detections[0].cylinder.axis);
  EXPECT_EQ(a.detections[0].cylinder.center, b.detections[0].cylinder.center);
  EXPECT_EQ(a.detections[0].cylinder.radius, b.detections[0].cylinder.radius);
  ASSERT_EQ(a.grasps.candidates.size(), b.grasps.candidates.size());
  for (size_t i = 0; i < a.grasps.candidates.size(); ++i) {
    EXPECT_EQ(a.grasps.candidates[i].position, b.grasps.candidates[i].position);
    EXPECT_EQ(a.grasps.candidates[i].quaternionWxyz(), b.grasps.candidates[i].quaternionWxyz());
    EXPECT_EQ(a.grasps.candidates[i].score, b.grasps.candidates[i].score);
  }
  // The bottom was snapped to the table: centre at half the true height.
  EXPECT_NEAR(a.detections[0].cylinder.center.z(), spec.height / 2, 0.003);
}

// A cylinder hanging 10 cm above the table (like a robot link reaching into the working volume)
// does not stand on it: no detection, and a note says why.
TEST(Pipeline, FloatingCylinderIsNotAnObjectOnTheTable) {
  testing::SceneSpec spec;
  spec.base = Eigen::Vector3d(0, 0, 0.10);
  spec.look_at = Eigen::Vector3d(0, 0, 0.16);
  const testing::Scene scene = testing::renderScene(spec);
  PipelineOptions options;
  options.viewpoint = scene.X_WC.translation().cast<float>();
  options.crop = Eigen::AlignedBox3f(Eigen::Vector3f(-1, -1, -0.1f), Eigen::Vector3f(1, 1, 1));
  std::mt19937_64 rng(1);
  const PerceptionResult r = runPipeline(scene.cloud, options, rng);
  EXPECT_TRUE(r.detections.empty());
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes[0].find("not standing on it"), std::string::npos) << r.notes[0];
}

}  // namespace
}  // namespace graspsim::perception
