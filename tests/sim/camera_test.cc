#include "sim/camera.h"

#include <gtest/gtest.h>

#include <random>

#include "perception/cloud.h"
#include "sim/self_filter.h"
#include "support/fixture_robots.h"
#include "test_scenes.h"

namespace graspsim::sim {

using common::PinholeIntrinsics;
using scenario::CameraNoise;
using scenario::ObjectInstance;
using scenario::Scenario;
using scenario::ShapeKind;
namespace {

class CameraTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A box and a cylinder on the table, the arm in view.
    ObjectInstance box;
    box.name = "box";
    box.shape = ShapeKind::kBox;
    box.size = Eigen::Vector3d(0.2, 0.3, 0.15);
    box.height = 0.15;
    box.mass = 1.0;
    box.X_WO.translation() << 0.55, -0.2, 0.075;
    box.rgba = {0.2f, 0.6f, 0.3f, 1.0f};
    scene_ = Scene::compile(testing::instanceOf(
        scenario_, {box, testing::cylinder("can", 0.45, 0.15, 0.035, 0.12)}));
  }
  Scenario scenario_ = testing::basicScenario();
  std::shared_ptr<const Scene> scene_;
};

TEST_F(CameraTest, IntrinsicsFollowTheVerticalFieldOfView) {
  const PinholeIntrinsics k = PinholeIntrinsics::fromFovy(640, 480, 90.0);
  EXPECT_NEAR(k.fy, 240.0, 1e-9);
  EXPECT_NEAR(k.fx, 240.0, 1e-9);
  EXPECT_NEAR(k.cx, 319.5, 1e-12);
  EXPECT_NEAR(k.cy, 239.5, 1e-12);
}

TEST_F(CameraTest, DepthMatchesRayCastsAlongPixelRays) {
  World world(scene_);
  Renderer renderer(scene_);
  const RgbdFrame f = renderer.capture(world, 0);
  ASSERT_EQ(f.depth.size(), 640u * 480u);
  const PinholeIntrinsics& k = f.intrinsics;
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> col(0, k.width - 1), row(0, k.height - 1);
  int checked = 0, tried = 0, edge_pixels = 0;
  double max_err = 0;
  while (checked < 200 && tried < 10000) {
    ++tried;
    const int u = col(rng), v = row(rng);
    // Ray through the pixel centre, in the optical frame with z = 1, then in the world.
    const Eigen::Vector3d ray_C((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
    const Eigen::Vector3d ray_W = f.X_WC.linear() * ray_C;
    const Eigen::Vector3d eye = f.X_WC.translation();
    int geom = -1;
    const double z_ray = mj_ray(world.model(), world.data(), eye.data(), ray_W.data(), nullptr, 1,
                                -1, &geom);  // distance in units of ray_W: depth along z
    if (z_ray < 0 || z_ray > 1.5) continue;
    const float z = f.depth[static_cast<size_t>(v) * k.width + u];
    ASSERT_GT(z, 0.0f) << "pixel (" << u << ", " << v << ") has no depth but the ray hits "
                       << mj_id2name(world.model(), mjOBJ_GEOM, geom);
    // Pixels on an edge may see another surface than the centre ray: skip those few.
    const double err = std::abs(z - z_ray);
    if (err > 0.01) {
      ++edge_pixels;
      continue;
    }
    max_err = std::max(max_err, err);
    ++checked;
  }
  EXPECT_EQ(checked, 200);
  EXPECT_LE(edge_pixels, 10) << "too many pixels disagree with their ray: not just edges";
  EXPECT_LE(max_err, 1e-3);
}

TEST_F(CameraTest, CloudOfTheBoxFacesLiesOnThem) {
  World world(scene_);
  Renderer renderer(scene_);
  const RgbdFrame f = renderer.capture(world, 0);
  const PinholeIntrinsics& k = f.intrinsics;
  const perception::PointCloud cloud = perception::cloudFromDepth(
      f.depth.data(), f.rgb.data(), {k.width, k.height, k.fx, k.fy, k.cx, k.cy}, f.X_WC);
  // The box (0.2 x 0.3 x 0.15 at (0.55, -0.2)): its top z = 0.15 and the face toward the camera
  // x = 0.65. Sample points inside each face (5 mm from the edges), look up the cloud point at
  // their pixel and require it on the face's plane.
  const Eigen::Isometry3d X_CW = f.X_WC.inverse();
  auto pointAt = [&](const Eigen::Vector3d& p_W) {
    const Eigen::Vector3d p_C = X_CW * p_W;
    const int u = static_cast<int>(std::lround(k.fx * p_C.x() / p_C.z() + k.cx));
    const int v = static_cast<int>(std::lround(k.fy * p_C.y() / p_C.z() + k.cy));
    return cloud.points[static_cast<size_t>(v) * k.width + u].cast<double>();
  };
  double max_top = 0, max_front = 0;
  for (double a = 0.0; a <= 1.0; a += 0.1) {
    for (double b = 0.0; b <= 1.0; b += 0.1) {
      const Eigen::Vector3d on_top(0.455 + 0.19 * a, -0.345 + 0.29 * b, 0.15);
      const Eigen::Vector3d on_front(0.65, -0.345 + 0.29 * a, 0.005 + 0.14 * b);
      const Eigen::Vector3d pt = pointAt(on_top), pf = pointAt(on_front);
      ASSERT_TRUE(perception::isFinite(pt.cast<float>()));
      ASSERT_TRUE(perception::isFinite(pf.cast<float>()));
      max_top = std::max(max_top, std::abs(pt.z() - 0.15));
      max_front = std::max(max_front, std::abs(pf.x() - 0.65));
    }
  }
  EXPECT_LE(max_top, 1e-3);
  EXPECT_LE(max_front, 1e-3);
}

TEST_F(CameraTest, RgbShowsTheRedCylinderWhereItIs) {
  World world(scene_);
  Renderer renderer(scene_);
  const RgbdFrame f = renderer.capture(world, 0);
  // Project the cylinder's centre into the image: the pixel there is red (image rows top-down).
  const Eigen::Vector3d p_C = f.X_WC.inverse() * Eigen::Vector3d(0.45, 0.15, 0.06);
  const int u = static_cast<int>(std::lround(f.intrinsics.fx * p_C.x() / p_C.z() + f.intrinsics.cx));
  const int v = static_cast<int>(std::lround(f.intrinsics.fy * p_C.y() / p_C.z() + f.intrinsics.cy));
  const uint8_t* px = &f.rgb[3 * (static_cast<size_t>(v) * f.intrinsics.width + u)];
  EXPECT_GT(px[0], 2 * px[1]) << "rgb " << +px[0] << " " << +px[1] << " " << +px[2];
  EXPECT_GT(px[0], 2 * px[2]);
  // The ray to the axis enters the (vertical) cylinder r / cos(elevation) before the axis.
  const Eigen::Vector3d ray_W = Eigen::Vector3d(0.45, 0.15, 0.06) - f.X_WC.translation();
  const double cos_elevation = ray_W.head<2>().norm() / ray_W.norm();
  const double expected_z = p_C.z() * (1.0 - 0.035 / cos_elevation / p_C.norm());
  EXPECT_NEAR(f.depth[static_cast<size_t>(v) * f.intrinsics.width + u], expected_z, 2e-3);
}

TEST_F(CameraTest, NoiseIsSeededAndDropsTheRequestedFraction) {
  std::vector<float> a(100000, 1.0f), b = a;
  const CameraNoise noise{0.002, 0.1};
  std::mt19937_64 r1(5), r2(5);
  applyDepthNoise(noise, a, r1);
  applyDepthNoise(noise, b, r2);
  EXPECT_EQ(a, b);
  int dropped = 0;
  double sum = 0, sq = 0;
  for (float z : a) {
    if (z == 0.0f) { ++dropped; continue; }
    sum += z - 1.0;
    sq += (z - 1.0) * (z - 1.0);
  }
  const int kept = static_cast<int>(a.size()) - dropped;
  EXPECT_NEAR(dropped / 100000.0, 0.1, 0.01);
  EXPECT_NEAR(std::sqrt(sq / kept), 0.002, 1e-4);
  EXPECT_NEAR(sum / kept, 0.0, 1e-4);
}


// The robot mask is MuJoCo's segmentation of the same view: exact for any geometry. The same
// arm as primitives (bundled) and as meshes (the yframes fixture), posed the same, reaching into
// the view: the masks agree but for the meshes' polygon edges, the rest of the depth image is
// the same, and the self filter removes the mask's points and nothing else.
TEST(RobotMaskTest, ExactForAMeshedArmAndTheSameAsForItsPrimitives) {
  const auto bundled = graspsim::testing::sceneOf(graspsim::testing::bundledScenario());
  const auto meshed = graspsim::testing::sceneOf(graspsim::testing::yframesScenario());
  const ArmVector q = (ArmVector(6) << 0.2, -1.1, 1.7, -2.0, -1.57, 0.3).finished();
  std::vector<RgbdFrame> frames;
  for (const auto& scene : {bundled, meshed}) {
    World world(scene);
    world.setArmQ(q);
    world.forward();
    Renderer renderer(scene);
    frames.push_back(renderer.capture(world, 0));
  }
  const RgbdFrame &a = frames[0], &b = frames[1];
  ASSERT_EQ(a.robot_mask.size(), a.depth.size());
  int both = 0, either = 0, same_depth = 0, outside = 0;
  for (size_t i = 0; i < a.depth.size(); ++i) {
    both += a.robot_mask[i] && b.robot_mask[i];
    either += a.robot_mask[i] || b.robot_mask[i];
    if (a.robot_mask[i] || b.robot_mask[i]) continue;
    ++outside;
    same_depth += std::abs(a.depth[i] - b.depth[i]) < 1e-4f;
  }
  std::printf("robot mask: %d pixels in either, intersection over union %.4f\n", either,
              static_cast<double>(both) / either);
  EXPECT_GT(either, 10000);  // the arm fills a good part of the 640x480 view
  EXPECT_GT(static_cast<double>(both) / either, 0.97);
  EXPECT_EQ(same_depth, outside);

  perception::PointCloud cloud = perception::cloudFromDepth(b.depth.data(), b.rgb.data(), b.intrinsics, b.X_WC);
  const perception::PointCloud before = cloud;
  const int removed = removeRobotPoints(b, cloud.points);
  int expected = 0;
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    const bool valid = before.points[i].allFinite();
    expected += valid && b.robot_mask[i];
    EXPECT_EQ(cloud.points[i].allFinite(), valid && !b.robot_mask[i]) << i;
  }
  EXPECT_EQ(removed, expected);
  EXPECT_GT(removed, 10000);
}

}  // namespace
}  // namespace graspsim::sim
