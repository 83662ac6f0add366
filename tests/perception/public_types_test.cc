// perception/public_types: detections and candidates to the public API's types and back are the
// same bits (float to double and back is exact), so that the built-in detector and generator
// through the registry give the records they gave before it.
#include "perception/public_types.h"

#include <gtest/gtest.h>

#include <random>

namespace graspsim::perception {
namespace {

Eigen::Vector3f randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<float> n;
  return Eigen::Vector3f(n(rng), n(rng), n(rng)).normalized();
}

TEST(PublicTypesTest, ACylinderGoesThereAndBackBitForBit) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> u(0.001f, 0.5f);
  for (int k = 0; k < 200; ++k) {
    Cylinder c;
    c.axis = randomUnit(rng);
    c.center = Eigen::Vector3f(u(rng), -u(rng), u(rng));
    c.radius = u(rng) / 7;
    c.height = u(rng);
    c.confidence = u(rng);
    c.rms = u(rng) / 100;
    c.coverage = u(rng);
    c.inliers = {3, 1, 4, 1, 5};
    Detection d = Detection::of(c, "side fit");
    d.cluster = 2;
    d.explained = u(rng);
    const graspsim::Detection pub = toPublic(d);
    EXPECT_NEAR((pub.axes.transpose() * pub.axes - Eigen::Matrix3d::Identity()).norm(), 0, 1e-6);
    EXPECT_EQ(pub.radius(), double(c.radius));
    const Detection back = fromPublic(pub);
    ASSERT_EQ(back.shape, Shape::kCylinder);
    EXPECT_EQ(back.cylinder.axis, c.axis);
    EXPECT_EQ(back.cylinder.center, c.center);
    EXPECT_EQ(back.cylinder.radius, c.radius);
    EXPECT_EQ(back.cylinder.height, c.height);
    EXPECT_EQ(back.cylinder.confidence, c.confidence);
    EXPECT_EQ(back.cylinder.rms, c.rms);
    EXPECT_EQ(back.cylinder.coverage, c.coverage);
    EXPECT_EQ(back.cylinder.inliers, c.inliers);
    EXPECT_EQ(back.cluster, 2);
    EXPECT_EQ(back.explained, d.explained);
    EXPECT_EQ(back.model, "side fit");
  }
}

TEST(PublicTypesTest, ABoxGoesThereAndBackBitForBitAndKeepsWhatItIs) {
  Box b;
  b.center = Eigen::Vector3f(0.4f, -0.1f, 0.05f);
  b.axes = Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  b.size = Eigen::Vector3f(0.07f, 0.05f, 0.1f);
  b.side_faces = 2;
  b.top_face = true;
  b.rms = 0.002f;
  b.confidence = 0.8f;
  for (const char* model : {"faces", "principal axes"}) {
    b.from_principal_axes = std::string(model) == "principal axes";
    const Detection back = fromPublic(toPublic(Detection::of(b, model)));
    ASSERT_EQ(back.shape, Shape::kBox);
    EXPECT_EQ(back.box.center, b.center);
    EXPECT_EQ(back.box.axes, b.axes);
    EXPECT_EQ(back.box.size, b.size);
    EXPECT_EQ(back.box.side_faces, 2);
    EXPECT_TRUE(back.box.top_face);
    EXPECT_EQ(back.box.rms, b.rms);
    EXPECT_EQ(back.box.from_principal_axes, b.from_principal_axes) << model;
  }
}

TEST(PublicTypesTest, ACandidatesPoseIsItsPositionAndOrientationAndItsWidthTheObjects) {
  GraspCandidate g;
  g.position = Eigen::Vector3f(0.5f, 0.1f, 0.07f);
  g.orientation = Eigen::Quaternionf(Eigen::AngleAxisf(2.0f, Eigen::Vector3f(1, 2, 3).normalized()));
  g.width = 0.071f;
  g.object_width = 0.065f;
  g.score = 0.77f;
  const graspsim::GraspCandidate pub = toPublic(g);
  EXPECT_EQ(pub.pose.translation(), g.position.cast<double>());
  EXPECT_EQ(pub.pose.linear(), g.orientation.cast<double>().toRotationMatrix());
  EXPECT_EQ(pub.width, double(g.object_width)) << "the pads' gap once closed";
  EXPECT_EQ(pub.score, double(g.score));
  const GraspCandidate drawn = fromPublic(pub, 3, GripperSpec{});
  EXPECT_EQ(drawn.object, 3);
  EXPECT_NEAR(drawn.width, 0.065f + GripperSpec{}.clearance, 1e-7) << "opened by the clearance";
  EXPECT_TRUE(drawn.orientation.isApprox(g.orientation, 1e-6f) ||
              drawn.orientation.coeffs().isApprox(-g.orientation.coeffs(), 1e-6f));
  // Straight down is a top grasp; level a side grasp.
  graspsim::GraspCandidate down;
  down.pose.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_EQ(fromPublic(down, 0, GripperSpec{}).kind, GraspCandidate::Kind::kTop);
  graspsim::GraspCandidate level;
  level.pose.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_EQ(fromPublic(level, 0, GripperSpec{}).kind, GraspCandidate::Kind::kSide);
}

}  // namespace
}  // namespace graspsim::perception
