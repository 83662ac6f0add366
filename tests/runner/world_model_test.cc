// runner/world_model on its own: perception's world model built from a look written here (a
// cloud and what the pipeline "found" in it, so that every number is known), and the oracle's
// built from a real simulated world and its rendered frame.
#include "runner/world_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "perception/public_types.h"
#include "scenario/colour.h"
#include "scenario/object_mesh.h"
#include "sim/camera.h"
#include "sim/test_scenes.h"

namespace graspsim::runner {
namespace {

using perception::Detection;
using perception::PointCloud;
using Rgb = std::array<uint8_t, 3>;

constexpr double kTable = 0.02;  // m, the table top's height in the synthetic looks

// A synthetic look, built point by point: each add* returns the indices of what it added.
struct Synthetic {
  PointCloud cloud;

  std::vector<int> add(const Eigen::Vector3f& p, Rgb rgb) {
    cloud.points.push_back(p);
    cloud.colors.push_back(rgb);
    cloud.width = static_cast<int>(cloud.points.size());
    cloud.height = 1;
    return {static_cast<int>(cloud.points.size()) - 1};
  }
  // The side of an upright cylinder standing on the table at (x, y).
  std::vector<int> cylinderSide(float x, float y, float r, float h, Rgb rgb) {
    std::vector<int> out;
    for (int a = 0; a < 36; ++a) {
      for (int k = 0; k <= 20; ++k) {
        const float t = 2 * std::numbers::pi_v<float> * a / 36;
        out.push_back(add({x + r * std::cos(t), y + r * std::sin(t), float(kTable) + h * k / 20}, rgb)[0]);
      }
    }
    return out;
  }
  // A filled block of points: a footprint lx x ly turned by yaw about its centre (x, y), from z0 to z1.
  std::vector<int> block(float x, float y, float lx, float ly, float yaw, float z0, float z1, Rgb rgb, float step) {
    std::vector<int> out;
    const Eigen::Rotation2Df R(yaw);
    for (float u = -lx / 2; u <= lx / 2 + 1e-6f; u += step) {
      for (float v = -ly / 2; v <= ly / 2 + 1e-6f; v += step) {
        for (float z = z0; z <= z1 + 1e-6f; z += step) {
          const Eigen::Vector2f p = Eigen::Vector2f(x, y) + R * Eigen::Vector2f(u, v);
          out.push_back(add({p.x(), p.y(), z}, rgb)[0]);
        }
      }
    }
    return out;
  }
};

Detection cylinderDetection(float x, float y, float r, float h, std::vector<int> inliers, int cluster) {
  perception::Cylinder c;
  c.center = Eigen::Vector3f(x, y, float(kTable) + h / 2);
  c.radius = r;
  c.height = h;
  c.inliers = std::move(inliers);
  c.confidence = 0.9f;
  Detection d = Detection::of(std::move(c), "side fit");
  d.cluster = cluster;
  return d;
}

std::vector<int> concat(std::vector<int> a, const std::vector<int>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

constexpr Rgb kRed{200, 40, 30}, kBlue{30, 60, 200};
constexpr std::array<float, 4> kRedRgba{0.8f, 0.2f, 0.15f, 1}, kBlueRgba{0.1f, 0.25f, 0.8f, 1},
    kGreenRgba{0.2f, 0.8f, 0.2f, 1};

TEST(MatchTargetTest, TheTargetIsTheDetectionOfItsColour) {
  Synthetic s;
  const std::vector<int> red = s.cylinderSide(0.5f, 0.0f, 0.03f, 0.1f, kRed);
  // The blue one in shade: half as bright; shading must not change its colour.
  const std::vector<int> blue = s.cylinderSide(0.5f, 0.2f, 0.03f, 0.1f, Rgb{15, 30, 100});
  const std::vector<Detection> found = {cylinderDetection(0.5f, 0.0f, 0.03f, 0.1f, red, 0),
                                        cylinderDetection(0.5f, 0.2f, 0.03f, 0.1f, blue, 1)};
  double distance = -1;
  EXPECT_EQ(matchTarget(s.cloud, found, kRedRgba, distance), 0);
  EXPECT_NEAR(distance, scenario::colourDistance({200, 40, 30}, {0.8, 0.2, 0.15}), 1e-6);
  EXPECT_EQ(matchTarget(s.cloud, found, kBlueRgba, distance), 1);
  EXPECT_LE(distance, scenario::kMaxSameColourDistance);
  // No detection is green: none is the target, with the nearest colour's distance.
  EXPECT_EQ(matchTarget(s.cloud, found, kGreenRgba, distance), -1);
  EXPECT_GT(distance, scenario::kMaxSameColourDistance);
  // A depth-only cloud tells no colours apart.
  PointCloud depth_only = s.cloud;
  depth_only.colors.clear();
  EXPECT_EQ(matchTarget(depth_only, found, kRedRgba, distance), -1);
  EXPECT_EQ(matchTarget(s.cloud, {}, kRedRgba, distance), -1);
}

// What the planner is told from a look: the detections by their own names, the upper part of an
// object above its model (a bottle's neck) raising its top, a neighbour clustered with it as a
// box of its own, and a cluster nothing explained as the box that bounds it along its principal
// axes, from the table up.
TEST(PerceivedObjectsTest, DetectionsNeighboursAndUnexplainedClustersAreObstacles) {
  Synthetic s;
  const std::vector<int> side = s.cylinderSide(0.5f, 0.0f, 0.03f, 0.1f, kRed);
  const std::vector<int> neck = s.block(0.5f, 0.0f, 0.01f, 0.01f, 0, kTable + 0.105f, kTable + 0.13f, kRed, 0.005f);
  const std::vector<int> neighbour =
      s.block(0.5f, 0.065f, 0.02f, 0.02f, 0, kTable + 0.02f, kTable + 0.06f, kBlue, 0.005f);  // 125 points
  const float yaw = 30 * std::numbers::pi_v<float> / 180;
  const std::vector<int> clutter =
      s.block(0.3f, -0.2f, 0.10f, 0.04f, yaw, kTable + 0.03f, kTable + 0.08f, kBlue, 0.01f);
  perception::PerceptionResult seen;
  seen.clusters = {concat(concat(side, neck), neighbour), clutter};
  seen.detections = {cylinderDetection(0.5f, 0.0f, 0.03f, 0.1f, side, 0)};

  const std::vector<scenario::ObjectInstance> objects = perceivedObjects(s.cloud, seen, kTable);
  ASSERT_EQ(objects.size(), 3u);
  // Object i < detections is detection i, named after its shape and index.
  const scenario::ObjectInstance& can = objects[0];
  EXPECT_EQ(can.name, "cylinder_0");
  EXPECT_EQ(can.shape, scenario::ShapeKind::kCylinder);
  EXPECT_NEAR(can.radius, 0.03, 1e-6);
  // Its top raised to the neck's, its bottom still on the table.
  EXPECT_NEAR(can.height, 0.13, 1e-3);
  EXPECT_NEAR(can.X_WO.translation().z() - can.height / 2, kTable, 1e-6);
  EXPECT_NEAR((can.X_WO.translation().head<2>() - Eigen::Vector2d(0.5, 0)).norm(), 0, 1e-6);
  EXPECT_TRUE(can.X_WO.linear().isIdentity(1e-6));

  const scenario::ObjectInstance& beside = objects[1];
  EXPECT_EQ(beside.name, "beside_cylinder_0_0");
  EXPECT_EQ(beside.shape, scenario::ShapeKind::kBox);
  EXPECT_NEAR(beside.X_WO.translation().y(), 0.065, 1e-3);
  EXPECT_NEAR(beside.X_WO.translation().z() - beside.size.z() / 2, kTable, 1e-6) << "from the table up";
  EXPECT_NEAR(beside.size.z(), 0.06, 1e-3);

  const scenario::ObjectInstance& box = objects[2];
  EXPECT_EQ(box.name, "cluster_1");
  EXPECT_EQ(box.shape, scenario::ShapeKind::kBox);
  // Along its principal axes: its own 10 x 4 cm, not the 11 x 8.5 cm of the world-aligned bound.
  const double lx = std::max(box.size.x(), box.size.y()), ly = std::min(box.size.x(), box.size.y());
  EXPECT_NEAR(lx, 0.10, 1e-3);
  EXPECT_NEAR(ly, 0.04, 1e-3);
  const Eigen::Vector3d long_axis = box.size.x() > box.size.y() ? box.X_WO.linear().col(0) : box.X_WO.linear().col(1);
  EXPECT_NEAR(std::abs(long_axis.dot(Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0))), 1.0, 1e-4);
  EXPECT_NEAR(box.size.z(), 0.08, 1e-3);  // from the table, not from its lowest point
  EXPECT_NEAR(box.height, box.size.z(), 1e-12);
  EXPECT_NEAR(box.X_WO.translation().z(), kTable + 0.04, 1e-3);
  EXPECT_NEAR((box.X_WO.translation().head<2>() - Eigen::Vector2d(0.3, -0.2)).norm(), 0, 1e-3);
  EXPECT_NEAR(box.X_WO.linear().determinant(), 1.0, 1e-9);
}

// A look's public side as the detector would give it: its findings, a camera above the table
// (the built-in generator prefers approaches from the sensor's side) and the table.
void finish(Look& look) {
  look.found = perception::toPublic(look.seen);
  CameraView camera;
  camera.name = "above";
  camera.X_WC.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);
  look.cameras = {camera};
  look.table.height = kTable;
  look.table.center = Eigen::Vector2d(0.5, 0.0);
  look.table.size = Eigen::Vector2d(0.8, 1.2);
}

TEST(PerceivedWorldTest, TheTargetIsFoundByColourAndTheGeneratorProposesOnlyItsGrasps) {
  Synthetic s;
  const std::vector<int> red = s.cylinderSide(0.5f, 0.0f, 0.03f, 0.1f, kRed);
  const std::vector<int> blue = s.cylinderSide(0.5f, 0.2f, 0.03f, 0.1f, kBlue);
  Look look;
  look.cloud = s.cloud;
  look.seen.clusters = {blue, red};
  look.seen.detections = {cylinderDetection(0.5f, 0.2f, 0.03f, 0.1f, blue, 0),
                          cylinderDetection(0.5f, 0.0f, 0.03f, 0.1f, red, 1)};
  finish(look);
  double distance = -1;
  const WorldModel red_world = perceivedWorld(look, kRedRgba, kTable, distance);
  ASSERT_EQ(red_world.objects.size(), 2u);
  EXPECT_EQ(red_world.target, 1);
  EXPECT_EQ(red_world.objects[1].name, "cylinder_1");
  EXPECT_LE(distance, scenario::kMaxSameColourDistance);
  EXPECT_TRUE(red_world.grasps.empty()) << "the grasps are the generator's";

  EpisodeExtensions builtin(sim::testing::basicScenario());
  std::vector<std::string> notes;
  const std::vector<planner::stages::GraspOption> grasps =
      graspsFor(builtin, {look, red_world.target, red_world.objects, Eigen::Isometry3d::Identity(), 0}, notes);
  ASSERT_FALSE(grasps.empty());
  EXPECT_LE(grasps.size(), kMaxGrasps);
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    SCOPED_TRACE(i);
    // On the red cylinder's axis, the pads its diameter apart, best first.
    EXPECT_LT((grasps[i].X_WT.translation().head<2>() - Eigen::Vector2d(0.5, 0.0)).norm(), 1e-3);
    EXPECT_NEAR(grasps[i].width, 0.06, 1e-6);
    if (i > 0) {
      EXPECT_LE(grasps[i].score, grasps[i - 1].score);
    }
  }

  const WorldModel green_world = perceivedWorld(look, kGreenRgba, kTable, distance);
  EXPECT_EQ(green_world.target, -1);
  EXPECT_EQ(green_world.objects.size(), 2u) << "the obstacles are still there";
}

TEST(PrimitiveOfTest, AMeshIsItsRoundBodyOrItsBoundsAtTheSamePose) {
  auto mesh = std::make_shared<scenario::ObjectMesh>();
  mesh->bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-0.04, -0.03, 0.0), Eigen::Vector3d(0.06, 0.03, 0.2));
  mesh->round = true;
  mesh->body_radius = 0.033;
  scenario::ObjectInstance o;
  o.name = "bottle";
  o.shape = scenario::ShapeKind::kMesh;
  o.mesh = mesh;
  o.scale = 2.0;
  o.size = mesh->bounds.sizes() * o.scale;
  o.height = o.size.z();
  o.mass = 0.4;
  o.friction = 0.7;
  o.X_WO = Eigen::Translation3d(0.5, 0.1, 0.02) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
  const scenario::ObjectInstance round = primitiveOf(o);
  EXPECT_EQ(round.shape, scenario::ShapeKind::kCylinder);
  EXPECT_EQ(round.mesh, nullptr);
  EXPECT_DOUBLE_EQ(round.radius, 0.066);
  EXPECT_DOUBLE_EQ(round.height, 0.4);
  // About the mesh's z axis (the bounds' off-centre x does not move it), half way up.
  EXPECT_TRUE(round.X_WO.translation().isApprox(Eigen::Vector3d(0.5, 0.1, 0.02 + 0.2)));
  EXPECT_TRUE(round.X_WO.linear().isApprox(o.X_WO.linear()));
  EXPECT_EQ(round.mass, 0.4);
  EXPECT_EQ(round.friction, 0.7);
  EXPECT_EQ(round.name, "bottle");

  mesh->round = false;
  const scenario::ObjectInstance box = primitiveOf(o);
  EXPECT_EQ(box.shape, scenario::ShapeKind::kBox);
  EXPECT_TRUE(box.size.isApprox(Eigen::Vector3d(0.2, 0.12, 0.4)));
  // The bounds' centre, (0.01, 0, 0.1) in the file, scaled and turned with the object.
  EXPECT_TRUE(box.X_WO.translation().isApprox(o.X_WO * Eigen::Vector3d(0.02, 0, 0.2)));
  // A primitive is returned as it is.
  scenario::ObjectInstance can = sim::testing::cylinder("can", 0.4, 0, 0.03, 0.1);
  const scenario::ObjectInstance same = primitiveOf(can);
  EXPECT_EQ(same.shape, can.shape);
  EXPECT_EQ(same.radius, can.radius);
  EXPECT_EQ(same.X_WO.matrix(), can.X_WO.matrix());
}

// The oracle's world: the true objects where they are now (not where they were drawn), the true
// target, and grasps generated on the true cylinder that avoid the neighbours the frame shows.
class TrueWorldTest : public ::testing::Test {
 protected:
  WorldModel oracle(double neighbour_gap, bool move_target) {
    const scenario::Scenario s = sim::testing::basicScenario();
    const double r = 0.03;
    scene_ = sim::Scene::compile(
        sim::testing::instanceOf(s, {sim::testing::cylinder("other", 0.45, -0.1 + 2 * r + neighbour_gap, r, 0.12),
                                     sim::testing::cylinder("can", 0.45, -0.1, r, 0.1)}));
    world_ = std::make_unique<sim::World>(scene_);
    if (move_target) {
      // Pick it up and set it down 5 cm along x: the instance still says where it was drawn.
      world_->data()->qpos[scene_->ids().object_qpos[1]] += 0.05;
    }
    world_->forward();
    sim::Renderer renderer(scene_);
    const sim::RgbdFrame frame = renderer.capture(*world_, 0);
    Look truth;
    WorldModel m = trueWorld(*world_, frame, s, 1, truth);
    EXPECT_EQ(truth.found.objects.size(), 1u);
    EpisodeExtensions builtin(s);
    std::vector<std::string> notes;
    m.grasps = graspsFor(builtin, {truth, 0, m.objects, Eigen::Isometry3d::Identity(), 0}, notes);
    return m;
  }

  std::shared_ptr<const sim::Scene> scene_;
  std::unique_ptr<sim::World> world_;
};

TEST_F(TrueWorldTest, TheTruthWhereItIsNowWithGraspsOnTheTrueCylinder) {
  const WorldModel m = oracle(0.5, true);
  ASSERT_EQ(m.objects.size(), 2u);
  EXPECT_EQ(m.target, 1);
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(m.objects[i].X_WO.isApprox(world_->objectPose(i), 1e-12)) << i;
  EXPECT_NEAR(m.objects[1].X_WO.translation().x(), 0.50, 1e-9);
  EXPECT_NEAR(scene_->instance().objects[1].X_WO.translation().x(), 0.45, 1e-12);
  EXPECT_EQ(m.objects[1].name, "can");
  ASSERT_FALSE(m.grasps.empty());
  EXPECT_LE(m.grasps.size(), 24u);
  const Eigen::Vector2d axis = world_->objectPose(1).translation().head<2>();
  for (size_t i = 0; i < m.grasps.size(); ++i) {
    SCOPED_TRACE(i);
    // Side and top grasps of a cylinder put the TCP on its axis, the pads a diameter apart.
    EXPECT_LT((m.grasps[i].X_WT.translation().head<2>() - axis).norm(), 1e-3);
    EXPECT_NEAR(m.grasps[i].width, 0.06, 1e-6);
    if (i > 0) {
      EXPECT_LE(m.grasps[i].score, m.grasps[i - 1].score) << "best first";
    }
  }
}

TEST_F(TrueWorldTest, ANeighbourInTheFrameRulesOutTheGraspsItBlocks) {
  const size_t alone = oracle(0.5, false).grasps.size();
  // 13 mm between the cans: a finger closing from that side would be in the other can, yet the
  // neighbour is beyond the target's own surface band (10 mm).
  const size_t crowded = oracle(0.013, false).grasps.size();
  EXPECT_GT(crowded, 0u);
  EXPECT_LT(crowded, alone) << "a neighbour 13 mm away blocks some approaches";
}

}  // namespace
}  // namespace graspsim::runner
