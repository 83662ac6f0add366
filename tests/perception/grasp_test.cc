#include "perception/grasp.h"

#include <gtest/gtest.h>

#include "perception/pipeline.h"
#include "synthetic_scene.h"

namespace graspsim::perception {
namespace {

PerceptionResult perceive(const testing::SceneSpec& spec) {
  const testing::Scene scene = testing::renderScene(spec);
  PipelineOptions options;
  options.viewpoint = scene.X_WC.translation().cast<float>();
  options.crop = Eigen::AlignedBox3f(Eigen::Vector3f(-1, -1, -0.1f), Eigen::Vector3f(1, 1, 1));
  std::mt19937_64 rng(5);
  return runPipeline(scene.cloud, options, rng);
}

// Lowest world z of the corners of a candidate's finger boxes.
float lowestFingerZ(const GraspCandidate& g, const GripperSpec& gripper) {
  float lowest = INFINITY;
  for (const FingerBox& box : fingerBoxes(g, gripper)) {
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3f sign(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
      const Eigen::Vector3f p = g.position + g.orientation * (box.center + sign.cwiseProduct(box.half_extent));
      lowest = std::min(lowest, p.z());
    }
  }
  return lowest;
}

TEST(Grasp, UprightCylinderBestCandidateOnAxisAndFingersClearOfTable) {
  testing::SceneSpec spec;
  spec.radius = 0.03;
  spec.height = 0.12;
  spec.base = Eigen::Vector3d(-0.02, 0.03, 0);
  const PerceptionResult r = perceive(spec);
  ASSERT_EQ(r.detections.size(), 1u);
  ASSERT_FALSE(r.grasps.candidates.empty());
  const GripperSpec gripper;
  const GraspCandidate& best = r.grasps.candidates.front();
  const Eigen::Vector2f axis_xy = spec.base.head<2>().cast<float>();
  EXPECT_LT((best.position.head<2>() - axis_xy).norm(), 0.003f);
  EXPECT_NEAR(best.position.z(), spec.height - 0.05, 0.005) << "side grasp TCP 5 cm below the top";
  EXPECT_GT(best.width, 2 * spec.radius);
  EXPECT_LE(best.width, gripper.max_stroke);
  EXPECT_NEAR(best.approach().norm(), 1.0f, 1e-5f);
  EXPECT_LT(std::abs(best.approach().dot(best.closing())), 1e-5f);
  for (size_t i = 1; i < r.grasps.candidates.size(); ++i) {
    EXPECT_GE(r.grasps.candidates[i - 1].score, r.grasps.candidates[i].score);
  }
  bool has_top = false;
  for (const GraspCandidate& g : r.grasps.candidates) {
    EXPECT_GT(lowestFingerZ(g, gripper), 0.0f) << "finger inside the table";
    EXPECT_GE(g.score, 0.0f);
    EXPECT_LE(g.score, 1.0f);
    if (g.kind == GraspCandidate::Kind::kTop) {
      has_top = true;
      EXPECT_LT(g.approach().z(), -0.99f) << "top grasps approach downward";
    } else {
      EXPECT_LT(std::abs(g.approach().z()), 0.02f) << "side grasps approach horizontally";
    }
  }
  EXPECT_TRUE(has_top);
}

TEST(Grasp, ShortCylinderKeepsFingersAboveTheTable) {
  testing::SceneSpec spec;
  spec.radius = 0.03;
  spec.height = 0.045;  // shorter than the 5 cm default TCP depth: the TCP must be clamped
  const PerceptionResult r = perceive(spec);
  ASSERT_EQ(r.detections.size(), 1u);
  ASSERT_FALSE(r.grasps.candidates.empty());
  for (const GraspCandidate& g : r.grasps.candidates) EXPECT_GT(lowestFingerZ(g, GripperSpec{}), 0.0f);
}

TEST(Grasp, WideCylinderIsRejectedForTheStroke) {
  testing::SceneSpec spec;
  spec.radius = 0.06;
  spec.height = 0.1;
  const PerceptionResult r = perceive(spec);
  ASSERT_EQ(r.detections.size(), 1u);
  EXPECT_NEAR(r.detections[0].cylinder.radius, 0.06, 0.002);
  EXPECT_TRUE(r.grasps.candidates.empty());
  ASSERT_EQ(r.grasps.rejections.size(), 1u);
  EXPECT_NE(r.grasps.rejections[0].find("exceeds the gripper stroke 85.0 mm"), std::string::npos)
      << r.grasps.rejections[0];
}

TEST(Grasp, CylinderNearTheStrokeIsApproachedFullyOpen) {
  testing::SceneSpec spec;
  spec.radius = 0.0405;  // 81 mm: less than the 6 mm clearance left, more than the 3 mm minimum
  spec.height = 0.12;
  const PerceptionResult r = perceive(spec);
  ASSERT_EQ(r.detections.size(), 1u);
  ASSERT_FALSE(r.grasps.candidates.empty()) << (r.grasps.rejections.empty() ? "" : r.grasps.rejections[0]);
  for (const GraspCandidate& g : r.grasps.candidates) EXPECT_FLOAT_EQ(g.width, GripperSpec{}.max_stroke);
  spec.radius = 0.042;  // 84 mm + 3 mm > 85 mm
  const PerceptionResult wide = perceive(spec);
  EXPECT_TRUE(wide.grasps.candidates.empty());
}

TEST(Grasp, TemporalFilterBlendsMatchingCandidates) {
  GraspCandidate previous;
  previous.object = 0;
  previous.position = Eigen::Vector3f(0, 0, 0);
  previous.score = 1.0f;
  GraspCandidate current = previous;
  current.position = Eigen::Vector3f(0.01f, 0, 0);
  current.score = 0.5f;
  GraspTemporalFilter filter;
  filter.update({previous});
  const std::vector<GraspCandidate> out = filter.update({current});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].position.x(), 0.007f, 1e-6f);
  EXPECT_NEAR(out[0].score, 0.65f, 1e-6f);
  current.position.x() = 0.5f;  // too far: a different candidate, left as is
  EXPECT_EQ(filter.update({current})[0].position.x(), 0.5f);
}

}  // namespace
}  // namespace graspsim::perception
