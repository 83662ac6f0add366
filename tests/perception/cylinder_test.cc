#include "perception/cylinder.h"

#include <gtest/gtest.h>
#include <numbers>

#include "perception/clustering.h"
#include "perception/filters.h"
#include "perception/normals.h"
#include "perception/plane.h"
#include "synthetic_scene.h"

namespace graspsim::perception {
namespace {

constexpr float kMinHeight = 0.015f;  // points this close to the table are left to the table

double angleDeg(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return std::acos(std::min(1.0f, std::abs(a.normalized().dot(b.normalized())))) * 180 / std::numbers::pi;
}

struct Detection {
  std::optional<Plane> plane;
  std::optional<Cylinder> cylinder;
};

// Table, then the largest cluster above it, then its cylinder (no axis constraint).
Detection detect(const testing::Scene& scene, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Eigen::Vector3f viewpoint = scene.X_WC.translation().cast<float>();
  const std::vector<int> valid = finiteIndices(scene.cloud);
  const std::vector<Eigen::Vector3f> normals = estimateNormals(scene.cloud, valid, viewpoint);
  Detection result;
  result.plane = fitPlane(scene.cloud, normals, valid, viewpoint, PlaneOptions{}, rng);
  if (!result.plane) return result;
  const std::vector<int> above = pointsAbovePlane(scene.cloud, valid, *result.plane, kMinHeight, 0.5f);
  const std::vector<std::vector<int>> clusters = euclideanClusters(scene.cloud, above);
  if (clusters.empty()) return result;
  CylinderOptions options;
  options.viewpoint = viewpoint;
  result.cylinder = fitCylinder(scene.cloud, normals, clusters.front(), options, rng);
  return result;
}

TEST(Cylinder, SyntheticSceneWithNoiseAndOutliers) {
  testing::SceneSpec spec;
  spec.radius = 0.035;
  spec.height = 0.11;
  spec.base = Eigen::Vector3d(0.03, 0.02, 0);
  spec.depth_noise = 0.001;
  spec.outlier_fraction = 0.2;
  const Detection d = detect(testing::renderScene(spec), 42);
  ASSERT_TRUE(d.plane);
  EXPECT_LT(angleDeg(d.plane->normal, Eigen::Vector3f::UnitZ()), 0.5);
  EXPECT_NEAR(d.plane->d, 0.0, 0.002);
  ASSERT_TRUE(d.cylinder);
  const Cylinder& c = *d.cylinder;
  EXPECT_LT(angleDeg(c.axis, Eigen::Vector3f::UnitZ()), 1.0);
  EXPECT_GT(c.axis.z(), 0) << "axis oriented toward the camera side";
  EXPECT_NEAR(c.radius, spec.radius, 0.001);
  // The visible side runs from the table cut-off to the top.
  const Eigen::Vector3f expected_center =
      (spec.base + Eigen::Vector3d(0, 0, 0.5 * (kMinHeight + spec.height))).cast<float>();
  EXPECT_LT((c.center - expected_center).norm(), 0.002) << c.center.transpose();
  EXPECT_GT(c.coverage, 0.3f);
  EXPECT_GT(c.confidence, 0.3f);
  EXPECT_LE(c.confidence, 1.0f);
}

TEST(Cylinder, SameSeedSameResult) {
  testing::SceneSpec spec;
  spec.outlier_fraction = 0.2;
  const testing::Scene scene = testing::renderScene(spec);
  const Detection a = detect(scene, 7), b = detect(scene, 7);
  ASSERT_TRUE(a.cylinder && b.cylinder);
  EXPECT_EQ(a.cylinder->axis, b.cylinder->axis);
  EXPECT_EQ(a.cylinder->center, b.cylinder->center);
  EXPECT_EQ(a.cylinder->radius, b.cylinder->radius);
  EXPECT_EQ(a.cylinder->inliers, b.cylinder->inliers);
  EXPECT_EQ(a.plane->inliers, b.plane->inliers);
}

TEST(Cylinder, RespectsRadiusLimitsAndAxisConstraint) {
  const testing::Scene scene = testing::renderScene(testing::SceneSpec{});
  const Eigen::Vector3f viewpoint = scene.X_WC.translation().cast<float>();
  const std::vector<int> valid = finiteIndices(scene.cloud);
  const std::vector<Eigen::Vector3f> normals = estimateNormals(scene.cloud, valid, viewpoint);
  const std::vector<int> body = cropBox(scene.cloud, Eigen::AlignedBox3f(Eigen::Vector3f(-0.1f, -0.1f, 0.015f),
                                                                         Eigen::Vector3f(0.1f, 0.1f, 0.2f)));
  std::mt19937_64 rng(3);
  CylinderOptions options;
  options.max_radius = 0.03f;  // true radius 0.04
  EXPECT_FALSE(fitCylinder(scene.cloud, normals, body, options, rng));
  options.max_radius = 0.1f;
  options.axis_direction = Eigen::Vector3f::UnitX();  // true axis is z
  EXPECT_FALSE(fitCylinder(scene.cloud, normals, body, options, rng));
  options.axis_direction = Eigen::Vector3f(0.1f, 0, 1).normalized();
  const auto fit = fitCylinder(scene.cloud, normals, body, options, rng);
  ASSERT_TRUE(fit);
  EXPECT_GT(fit->axis.z(), 0.99f);
}

}  // namespace
}  // namespace graspsim::perception
