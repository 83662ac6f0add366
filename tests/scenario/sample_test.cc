// scenario::sample beyond what scenario_test checks of it (one seed, its ranges and the first
// object's draws): mesh objects (scale, mass from density, the lowest vertex on the table),
// counted copies, cameras aimed by a drawn look_at, and the draw order's consequences that keep
// instances stable when a file is edited elsewhere (fixed values draw nothing, objects are drawn
// before cameras, in file order).
#include "scenario/sample.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "scenario/object_mesh.h"
#include "support/files.h"

namespace graspsim::scenario {
namespace {

using common::Distribution;

std::string scenarioPath(const std::string& name) { return std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/" + name; }

void expectWithin(double v, const Distribution& d, const std::string& what) {
  EXPECT_GE(v, d.lo()) << what;
  EXPECT_LE(v, d.hi()) << what;
}

// Exactly equal objects (the sampler is deterministic to the bit).
void expectSameObjects(const std::vector<ObjectInstance>& a, const std::vector<ObjectInstance>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name) << i;
    EXPECT_EQ(a[i].radius, b[i].radius) << i;
    EXPECT_EQ(a[i].size, b[i].size) << i;
    EXPECT_EQ(a[i].mass, b[i].mass) << i;
    EXPECT_EQ(a[i].friction, b[i].friction) << i;
    EXPECT_EQ(a[i].scale, b[i].scale) << i;
    EXPECT_EQ(a[i].X_WO.matrix(), b[i].X_WO.matrix()) << i;
  }
}

// The bundled cereal box: a mesh with a drawn scale and a drawn density.
TEST(SampleMeshTest, ScaleAndDensityAreDrawnAndTheLowestVertexRestsOnTheTable) {
  const Scenario s = loadScenario(scenarioPath("pick_cereal_box.yaml"));
  const ObjectSpec& spec = s.objects.at(0);
  ASSERT_EQ(spec.shape, ShapeKind::kMesh);
  ASSERT_TRUE(spec.density.has_value());
  const ObjectMesh& mesh = *spec.mesh;
  std::set<double> scales;
  for (uint64_t seed = 0; seed < 50; ++seed) {
    SCOPED_TRACE(seed);
    const ObjectInstance o = sample(s, seed).objects.at(0);
    ASSERT_EQ(o.shape, ShapeKind::kMesh);
    ASSERT_EQ(o.mesh.get(), spec.mesh.get());  // the spec's one mesh, shared
    expectWithin(o.scale, spec.scale, "scale");
    scales.insert(o.scale);
    // The size is the file's bounds in metres; the mass the density times the solid's volume.
    EXPECT_TRUE(o.size.isApprox(mesh.bounds.sizes() * o.scale, 1e-12));
    EXPECT_DOUBLE_EQ(o.height, o.size.z());
    const double density = o.mass / (mesh.solid.volume * std::pow(o.scale, 3));
    expectWithin(density, *spec.density, "density");
    expectWithin(o.friction, spec.friction, "friction");
    // The frame is the file's origin at the drawn position, upright.
    expectWithin(o.X_WO.translation().x(), spec.xy[0], "x");
    expectWithin(o.X_WO.translation().y(), spec.xy[1], "y");
    EXPECT_NEAR(o.X_WO.linear().col(2).z(), 1.0, 1e-12);
    double lowest = std::numeric_limits<double>::infinity();
    double reach = 0;  // the farthest vertex from the frame's z axis, m
    for (const Eigen::Vector3d& v : mesh.visual.vertices) {
      const Eigen::Vector3d p = o.X_WO * (o.scale * v);
      lowest = std::min(lowest, p.z());
      reach = std::max(reach, (p - o.X_WO.translation()).head<2>().norm());
    }
    EXPECT_NEAR(lowest, s.table.height, 1e-9);
    // Its whole footprint is on the table.
    EXPECT_LE(std::abs(o.X_WO.translation().x() - s.table.center_xy[0]) + reach, s.table.size[0] / 2 + 1e-9);
    EXPECT_LE(std::abs(o.X_WO.translation().y() - s.table.center_xy[1]) + reach, s.table.size[1] / 2 + 1e-9);
  }
  EXPECT_EQ(scales.size(), 50u) << "the scale is drawn, not fixed";
}

// The bundled clutter: a target and two counted obstacle kinds, [1, 2] copies each.
TEST(SampleCountTest, CopiesAreNamedCountedAndDrawnEachOnItsOwn) {
  const Scenario s = loadScenario(scenarioPath("clutter.yaml"));
  std::set<int> counts_seen;
  for (uint64_t seed = 0; seed < 60; ++seed) {
    SCOPED_TRACE(seed);
    const SceneInstance inst = sample(s, seed);
    EXPECT_EQ(inst.objects.at(0).name, "can");
    EXPECT_EQ(inst.objects.at(0).spec, 0);
    EXPECT_EQ(inst.targetIndex(), 0);
    for (int spec = 1; spec < static_cast<int>(s.objects.size()); ++spec) {
      const ObjectSpec& os = s.objects[static_cast<size_t>(spec)];
      ASSERT_TRUE(os.count.has_value());
      std::vector<const ObjectInstance*> copies;
      for (const ObjectInstance& o : inst.objects) {
        if (o.spec == spec) copies.push_back(&o);
      }
      const int n = static_cast<int>(copies.size());
      EXPECT_GE(n, (*os.count)[0]);
      EXPECT_LE(n, (*os.count)[1]);
      counts_seen.insert(spec * 10 + n);
      for (int k = 0; k < n; ++k) {
        const ObjectInstance& o = *copies[static_cast<size_t>(k)];
        // name_1 .. name_n, in order, each with its own draws within the spec's ranges.
        EXPECT_EQ(o.name, os.name + "_" + std::to_string(k + 1));
        EXPECT_EQ(o.shape, os.shape);
        expectWithin(o.mass, os.mass, o.name + " mass");
        expectWithin(o.height, os.height, o.name + " height");
        expectWithin(o.X_WO.translation().x(), os.xy[0], o.name + " x");
        if (k > 0) {
          EXPECT_NE(o.mass, copies[0]->mass) << o.name;
          EXPECT_NE(o.X_WO.translation(), copies[0]->X_WO.translation()) << o.name;
        }
      }
    }
    // The copies follow their spec in file order: the spec index never decreases.
    for (size_t i = 1; i < inst.objects.size(); ++i) EXPECT_LE(inst.objects[i - 1].spec, inst.objects[i].spec);
  }
  // Both ends of each count are drawn over 60 seeds (a count stuck at lo or hi fails this).
  EXPECT_EQ(counts_seen, (std::set<int>{11, 12, 21, 22}));
}

// A camera with a drawn look_at: its optical axis goes from the drawn eye through a point of the
// look_at ranges, and the image is upright (x horizontal).
TEST(SampleCameraTest, ADrawnLookAtAimsTheOpticalAxisIntoItsRanges) {
  Scenario s = loadScenario(scenarioPath("pick_cylinder.yaml"));
  ASSERT_FALSE(s.cameras.empty());
  CameraSpec& cam = s.cameras[0];
  cam.quaternion.reset();
  cam.position = {Distribution{Distribution::Kind::kUniform, 1.0, 1.2, {}},
                  Distribution{Distribution::Kind::kUniform, -0.1, 0.1, {}}, Distribution::fixed(0.7)};
  cam.look_at = std::array<Distribution, 3>{Distribution{Distribution::Kind::kUniform, 0.3, 0.6, {}},
                                            Distribution{Distribution::Kind::kUniform, -0.05, 0.05, {}},
                                            Distribution::fixed(0.1)};
  std::set<double> eyes;
  for (uint64_t seed = 0; seed < 50; ++seed) {
    SCOPED_TRACE(seed);
    const CameraInstance c = sample(s, seed).cameras.at(0);
    const Eigen::Vector3d eye = c.X_WC.translation();
    expectWithin(eye.x(), cam.position[0], "eye x");
    expectWithin(eye.y(), cam.position[1], "eye y");
    EXPECT_EQ(eye.z(), 0.7);
    eyes.insert(eye.x());
    const Eigen::Matrix3d R = c.X_WC.linear();
    EXPECT_TRUE((R.transpose() * R).isIdentity(1e-12));
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    // Where the optical axis meets the look_at plane z = 0.1.
    const Eigen::Vector3d z = R.col(2);
    ASSERT_LT(z.z(), 0);
    const Eigen::Vector3d target = eye + (0.1 - eye.z()) / z.z() * z;
    EXPECT_GE(target.x(), 0.3 - 1e-9);
    EXPECT_LE(target.x(), 0.6 + 1e-9);
    EXPECT_GE(target.y(), -0.05 - 1e-9);
    EXPECT_LE(target.y(), 0.05 + 1e-9);
    EXPECT_NEAR(R.col(0).z(), 0.0, 1e-12);  // image x is horizontal
    EXPECT_LT(R.col(1).z(), 0.0);           // image down is world down
  }
  EXPECT_EQ(eyes.size(), 50u);
}

TEST(SampleCameraTest, ACameraLookingAtItsOwnPositionIsASampleErrorNamingIt) {
  Scenario s = loadScenario(scenarioPath("pick_cylinder.yaml"));
  CameraSpec& cam = s.cameras.at(0);
  cam.name = "cyclops";
  cam.quaternion.reset();
  cam.position = {Distribution::fixed(1.0), Distribution::fixed(0.0), Distribution::fixed(0.6)};
  cam.look_at = cam.position;
  try {
    sample(s, 1);
    FAIL() << "no SampleError";
  } catch (const SampleError& e) {
    EXPECT_NE(std::string(e.what()).find("camera 'cyclops' looks at its own position"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(s.file, 0), 0u) << e.what();
  }
}

// The documented draw order keeps an instance's draws where they were when a file is edited
// elsewhere: a fixed value draws nothing (changing it moves no other draw), cameras draw after
// every object, and an object draws after the ones before it.
TEST(SampleDrawOrderTest, EditsAfterADrawOrOfFixedValuesLeaveTheOtherDrawsAsTheyWere) {
  const Scenario base = loadScenario(scenarioPath("clutter.yaml"));
  ASSERT_EQ(base.objects.size(), 3u);

  Scenario other_fixed = base;  // the first obstacle's friction is fixed: another fixed value
  ASSERT_EQ(other_fixed.objects[1].friction.kind, Distribution::Kind::kFixed);
  other_fixed.objects[1].friction = Distribution::fixed(other_fixed.objects[1].friction.a * 0.5);

  Scenario more_cameras = base;  // a second camera, drawn from a range
  CameraSpec extra = base.cameras.at(0);
  extra.name = "side";
  extra.position[1] = Distribution{Distribution::Kind::kUniform, 0.5, 0.7, {}};
  more_cameras.cameras.push_back(extra);

  Scenario last_changed = base;  // the last object's ranges changed
  last_changed.objects[2].mass = Distribution{Distribution::Kind::kUniform, 1.0, 2.0, {}};

  for (uint64_t seed = 0; seed < 20; ++seed) {
    SCOPED_TRACE(seed);
    const SceneInstance a = sample(base, seed);

    const SceneInstance b = sample(other_fixed, seed);
    ASSERT_EQ(b.objects.size(), a.objects.size());
    for (size_t i = 0; i < a.objects.size(); ++i) {
      EXPECT_EQ(b.objects[i].X_WO.matrix(), a.objects[i].X_WO.matrix()) << i;
      EXPECT_EQ(b.objects[i].mass, a.objects[i].mass) << i;
    }
    EXPECT_EQ(b.cameras[0].X_WC.matrix(), a.cameras[0].X_WC.matrix());

    const SceneInstance c = sample(more_cameras, seed);
    expectSameObjects(c.objects, a.objects);
    ASSERT_EQ(c.cameras.size(), 2u);
    EXPECT_EQ(c.cameras[0].X_WC.matrix(), a.cameras[0].X_WC.matrix());
    expectWithin(c.cameras[1].X_WC.translation().y(), extra.position[1], "side y");

    // Everything up to the last object's first draw is as it was.
    const SceneInstance d = sample(last_changed, seed);
    size_t before_last = 0;
    while (before_last < a.objects.size() && a.objects[before_last].spec < 2) ++before_last;
    ASSERT_GE(d.objects.size(), before_last);
    expectSameObjects(std::vector<ObjectInstance>(d.objects.begin(), d.objects.begin() + before_last),
                      std::vector<ObjectInstance>(a.objects.begin(), a.objects.begin() + before_last));
    for (size_t i = before_last; i < d.objects.size(); ++i)
      expectWithin(d.objects[i].mass, last_changed.objects[2].mass, "mass");
  }
}

// A normal's draws are redrawn, not clamped, into mean +- 3 sigma: none outside, and none piled
// up at the bounds. (A Scenario built in code is not validated, so sigma may be large.)
TEST(SampleDistributionTest, ANormalIsTruncatedByRedrawingNotByClamping) {
  Scenario s = loadScenario(scenarioPath("pick_cylinder.yaml"));
  ObjectSpec& can = s.objects.at(0);
  can.mass = Distribution{Distribution::Kind::kNormal, 1.0, 0.3, {}};
  int outer = 0, at_bound = 0;
  const int n = 2000;
  for (uint64_t seed = 0; seed < n; ++seed) {
    const double m = sample(s, seed).objects[0].mass;
    ASSERT_GE(m, 0.1) << seed;
    ASSERT_LE(m, 1.9) << seed;
    if (std::abs(m - 1.0) > 0.6) ++outer;  // beyond 2 sigma
    if (m == 0.1 || m == 1.9) ++at_bound;
  }
  EXPECT_EQ(at_bound, 0);
  // 4.3 % of a normal lies between 2 and 3 sigma; clamping at 2 sigma or a uniform draw would
  // not give this share.
  EXPECT_GT(outer, n * 0.025);
  EXPECT_LT(outer, n * 0.065);
}

}  // namespace
}  // namespace graspsim::scenario
