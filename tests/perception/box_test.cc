// Boxes and lids: which model explains a cluster, and how well it measures the object.
#include "perception/box.h"

#include <gtest/gtest.h>
#include <numbers>

#include "perception/outline.h"
#include "perception/pipeline.h"
#include "synthetic_scene.h"

namespace graspsim::perception {
namespace {

PerceptionResult perceive(const testing::SceneSpec& spec, uint64_t seed = 3) {
  const testing::Scene scene = testing::renderScene(spec);
  PipelineOptions options;
  options.viewpoint = scene.X_WC.translation().cast<float>();
  options.crop = Eigen::AlignedBox3f(Eigen::Vector3f(-1, -1, -0.1f), Eigen::Vector3f(1, 1, 1));
  std::mt19937_64 rng(seed);
  return runPipeline(scene.cloud, options, rng);
}

// The yaw of a box axis folded into [0, 90) degrees: a box looks the same every quarter turn.
double foldedYawDeg(const Eigen::Vector3f& x_axis) {
  const double yaw = std::atan2(x_axis.y(), x_axis.x()) * 180 / std::numbers::pi;
  return std::fmod(std::fmod(yaw, 90.0) + 90.0, 90.0);
}

double yawErrorDeg(const Eigen::Vector3f& x_axis, double true_yaw_rad) {
  const double e = std::abs(foldedYawDeg(x_axis) - std::fmod(true_yaw_rad * 180 / std::numbers::pi + 360.0, 90.0));
  return std::min(e, 90.0 - e);
}

// Extents matched to the true x and y by the axis nearer the true x.
Eigen::Vector2f matchedSize(const Box& box, double true_yaw) {
  const Eigen::Vector3f true_x(float(std::cos(true_yaw)), float(std::sin(true_yaw)), 0);
  return std::abs(box.axes.col(0).dot(true_x)) >= std::abs(box.axes.col(1).dot(true_x))
             ? Eigen::Vector2f(box.size.x(), box.size.y())
             : Eigen::Vector2f(box.size.y(), box.size.x());
}

TEST(Outline, HullRectangleAndCircleOfKnownShapes) {
  std::vector<Eigen::Vector2f> square;
  for (int i = 0; i <= 20; ++i) {
    for (int j = 0; j <= 10; ++j) square.emplace_back(0.1f + 0.004f * float(i), -0.02f + 0.004f * float(j));
  }
  const std::vector<Eigen::Vector2f> hull = convexHull(square);
  EXPECT_EQ(hull.size(), 4u) << "collinear edge points are dropped";
  EXPECT_NEAR(polygonArea(hull), 0.08f * 0.04f, 1e-6f);
  const std::optional<Rectangle> r = minAreaRectangle(hull);
  ASSERT_TRUE(r);
  EXPECT_NEAR(std::max(r->size.x(), r->size.y()), 0.08f, 1e-5f);
  EXPECT_NEAR(std::min(r->size.x(), r->size.y()), 0.04f, 1e-5f);
  EXPECT_NEAR((r->center - Eigen::Vector2f(0.14f, 0.0f)).norm(), 0.0f, 1e-5f);
  EXPECT_NEAR(distanceToBoundary(*r, Eigen::Vector2f(0.14f, 0.0f)), 0.02f, 1e-5f);
  std::vector<Eigen::Vector2f> ring;
  for (int k = 0; k < 36; ++k) {
    const float a = float(k) * float(std::numbers::pi) / 18;
    ring.emplace_back(0.3f + 0.05f * std::cos(a), -0.1f + 0.05f * std::sin(a));
  }
  const std::optional<Circle> c = fitCircle(ring);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->radius, 0.05f, 1e-5f);
  EXPECT_NEAR((c->center - Eigen::Vector2f(0.3f, -0.1f)).norm(), 0.0f, 1e-5f);
  EXPECT_FALSE(fitCircle({{0, 0}, {1, 1}, {2, 2}})) << "collinear points have no circle";
}

// Yawed boxes seen from the side and above: a box, with its size and yaw, and grasps across
// the faces that fit the stroke only.
TEST(BoxDetection, YawedBoxesAreMeasured) {
  for (const double yaw_deg : {0.0, 20.0, 37.0, 63.0}) {
    SCOPED_TRACE("yaw " + std::to_string(yaw_deg));
    testing::SceneSpec spec;
    spec.box = true;
    spec.box_size = Eigen::Vector2d(0.06, 0.10);
    spec.height = 0.14;
    spec.yaw = yaw_deg * std::numbers::pi / 180;
    spec.base = Eigen::Vector3d(0.02, 0.01, 0);
    const PerceptionResult r = perceive(spec);
    ASSERT_EQ(r.detections.size(), 1u) << (r.notes.empty() ? "" : r.notes[0]);
    const Detection& d = r.detections[0];
    ASSERT_EQ(d.shape, Shape::kBox) << r.notes[0];
    EXPECT_FALSE(d.box.from_principal_axes);
    EXPECT_LT(yawErrorDeg(d.box.axes.col(0), spec.yaw), 2.0);
    const Eigen::Vector2f size = matchedSize(d.box, spec.yaw);
    EXPECT_NEAR(size.x(), 0.06f, 0.004f);
    EXPECT_NEAR(size.y(), 0.10f, 0.004f);
    EXPECT_NEAR(d.box.size.z(), 0.14f, 0.004f);
    EXPECT_LT((d.box.center - Eigen::Vector3f(0.02f, 0.01f, 0.07f)).norm(), 0.004f);
    ASSERT_FALSE(r.grasps.candidates.empty());
    for (const GraspCandidate& g : r.grasps.candidates) {
      // Only the 60 mm faces fit the 85 mm stroke: every grasp closes across them.
      EXPECT_NEAR(g.object_width, size.x(), 1e-6f);
      const Eigen::Vector3f true_x(float(std::cos(spec.yaw)), float(std::sin(spec.yaw)), 0);
      EXPECT_GT(std::abs(g.closing().dot(true_x)), 0.99f);
    }
    EXPECT_EQ(r.grasps.rejections.size(), 1u) << "the 100 mm faces are too wide";
  }
}

// A can seen from straight above shows its lid only: a cylinder from the top disc, with its
// radius and height. A box seen from above stays a box.
TEST(BoxDetection, TopDownViewTellsACanFromABox) {
  testing::SceneSpec can;
  can.radius = 0.035;
  can.height = 0.11;
  can.camera = Eigen::Vector3d(0.0, 0.0, 1.2);
  can.look_at = Eigen::Vector3d(0.0, 0.001, 0.0);
  const PerceptionResult c = perceive(can);
  ASSERT_EQ(c.detections.size(), 1u) << c.clusters.size() << " clusters; " << (c.notes.empty() ? "" : c.notes[0]);
  ASSERT_EQ(c.detections[0].shape, Shape::kCylinder) << c.notes[0];
  EXPECT_EQ(c.detections[0].model, "top disc");
  EXPECT_NEAR(c.detections[0].cylinder.radius, 0.035f, 0.002f);
  EXPECT_NEAR(c.detections[0].cylinder.height, 0.11f, 0.004f);
  EXPECT_LT(c.detections[0].cylinder.center.head<2>().norm(), 0.003f);
  EXPECT_FALSE(c.grasps.candidates.empty());

  testing::SceneSpec box = can;
  box.box = true;
  box.box_size = Eigen::Vector2d(0.07, 0.05);
  box.yaw = 0.4;
  const PerceptionResult b = perceive(box);
  ASSERT_EQ(b.detections.size(), 1u);
  ASSERT_EQ(b.detections[0].shape, Shape::kBox) << b.notes[0];
  const Eigen::Vector2f size = matchedSize(b.detections[0].box, box.yaw);
  EXPECT_NEAR(size.x(), 0.07f, 0.004f);
  EXPECT_NEAR(size.y(), 0.05f, 0.004f);
  EXPECT_NEAR(b.detections[0].box.size.z(), 0.11f, 0.004f);
}

// Cylinders seen from the side stay cylinders when a box is also tried.
TEST(BoxDetection, CylinderIsNotMistakenForABox) {
  for (const double radius : {0.02, 0.03, 0.045}) {
    testing::SceneSpec spec;
    spec.radius = radius;
    const PerceptionResult r = perceive(spec);
    ASSERT_EQ(r.detections.size(), 1u);
    EXPECT_EQ(r.detections[0].shape, Shape::kCylinder) << r.notes[0];
  }
}

// A ball is neither a cylinder nor a box: the principal-axes fallback bounds it, and its grasps
// score below any fitted model's (confidence 0 leaves at most 0.5).
TEST(BoxDetection, AnUnknownShapeGetsItsPrincipalAxesBoundsScoredLower) {
  testing::SceneSpec spec;
  spec.sphere = true;
  spec.radius = 0.035;
  const PerceptionResult r = perceive(spec);
  ASSERT_EQ(r.detections.size(), 1u) << (r.notes.empty() ? "" : r.notes[0]);
  const Detection& d = r.detections[0];
  ASSERT_EQ(d.shape, Shape::kBox) << r.notes[0];
  EXPECT_TRUE(d.box.from_principal_axes);
  EXPECT_EQ(d.model, "principal axes");
  EXPECT_NE(r.notes[0].find("unknown shape"), std::string::npos) << r.notes[0];
  // The visible half of the ball: its top and the camera's side, from the table up.
  EXPECT_NEAR(d.box.size.z(), 0.07f, 0.004f);
  EXPECT_LE(std::max(d.box.size.x(), d.box.size.y()), 0.074f);
  ASSERT_FALSE(r.grasps.candidates.empty());
  for (const GraspCandidate& g : r.grasps.candidates) EXPECT_LE(g.score, 0.5f);
}

// Seen from straight above, a ball shows its upper half only: a 10 cm ball's cluster ends at
// its equator, 5 cm above the table (beyond the 4.5 cm that count as reaching down), yet the
// table is hidden under it, so it stands there. The fallback bounds it from the table up; a
// 7 cm ball, which reaches down, gets grasps from above scored below any fitted model's.
TEST(BoxDetection, AnUnknownShapeSeenOnlyFromAboveGetsTheFallbackToo) {
  for (const double radius : {0.05, 0.035}) {
    SCOPED_TRACE("radius " + std::to_string(radius));
    testing::SceneSpec spec;
    spec.sphere = true;
    spec.radius = radius;
    spec.camera = Eigen::Vector3d(0.0, 0.001, 1.2);
    spec.look_at = Eigen::Vector3d(0, 0, 0);
    const PerceptionResult r = perceive(spec);
    ASSERT_EQ(r.detections.size(), 1u) << (r.notes.empty() ? "" : r.notes[0]);
    const Detection& d = r.detections[0];
    ASSERT_EQ(d.shape, Shape::kBox) << r.notes[0];
    EXPECT_TRUE(d.box.from_principal_axes) << r.notes[0];
    EXPECT_NEAR(d.box.size.z(), 2 * radius, 0.004);
    EXPECT_NEAR(std::max(d.box.size.x(), d.box.size.y()), 2 * radius, 0.006);
    for (const GraspCandidate& g : r.grasps.candidates) EXPECT_LE(g.score, 0.5f);
    if (radius < 0.04) {
      EXPECT_FALSE(r.grasps.candidates.empty());
    } else {
      EXPECT_TRUE(r.grasps.candidates.empty());  // 100 mm: wider than the stroke
    }
  }
}

TEST(BoxDetection, SameSeedSameBox) {
  testing::SceneSpec spec;
  spec.box = true;
  spec.yaw = 0.3;
  const PerceptionResult a = perceive(spec, 7), b = perceive(spec, 7);
  ASSERT_EQ(a.detections.size(), 1u);
  ASSERT_EQ(b.detections.size(), 1u);
  EXPECT_EQ(a.detections[0].box.center, b.detections[0].box.center);
  EXPECT_EQ(a.detections[0].box.size, b.detections[0].box.size);
  EXPECT_EQ(a.detections[0].box.inliers, b.detections[0].box.inliers);
}

}  // namespace
}  // namespace graspsim::perception
