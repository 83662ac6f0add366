// Mesh objects: reading and measuring mesh files (scenario/object_mesh), the scenario's mesh keys,
// and the compiled scene's mesh bodies.
#include "scenario/object_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "scenario/sample.h"
#include "scenario/scenario.h"
#include "sim/scene.h"
#include "support/files.h"

namespace graspsim::scenario {
namespace {

using sim::ArmVector;
using sim::Scene;
using sim::World;

namespace fs = std::filesystem;

const std::string kObjects = std::string(GRASPSIM_SOURCE_DIR) + "/models/objects/";

class MeshFiles : public graspsim::testing::TempDirTest {
 protected:
  // The message of readMesh on `path`, or "" when it reads.
  static std::string errorOf(const std::string& path) {
    try {
      readMesh(path);
    } catch (const MeshError& e) {
      return e.what();
    }
    return "";
  }
};

TEST(ObjectMeshTest, TheCerealBoxMeasuresAsTheBoxItIs) {
  const auto m = loadObjectMesh(kObjects + "cereal_box.ply", {});
  EXPECT_TRUE(m->closed);
  const double a = 0.06, b = 0.19, c = 0.25;
  EXPECT_NEAR(m->mesh_volume, a * b * c, 1e-9);
  EXPECT_NEAR(m->hull_volume, a * b * c, 1e-9);
  EXPECT_NEAR(m->solid.centroid.z(), c / 2, 1e-9);
  const double v = a * b * c;  // unit density: mass = volume
  EXPECT_NEAR(m->solid.inertia(0, 0), v / 12 * (b * b + c * c), 1e-10);
  EXPECT_NEAR(m->solid.inertia(1, 1), v / 12 * (a * a + c * c), 1e-10);
  EXPECT_NEAR(m->solid.inertia(2, 2), v / 12 * (a * a + b * b), 1e-10);
  EXPECT_NEAR(m->solid.inertia(0, 1), 0, 1e-12);
  EXPECT_FALSE(m->round);  // a box seen from above
}

// The bottle is a surface of revolution: its volume is the profile's (within the polygon's
// deficit), it is round, and nearly convex.
TEST(ObjectMeshTest, TheBottleIsRoundAndNearlyConvex) {
  const auto m = loadObjectMesh(kObjects + "bottle.obj", {});
  EXPECT_TRUE(m->closed);
  EXPECT_TRUE(m->round);
  EXPECT_NEAR(m->body_radius, 0.033, 2e-4);
  EXPECT_NEAR(m->bounds.max().z(), 0.225, 1e-6);
  EXPECT_NEAR(m->bounds.min().z(), 0.0, 1e-9);
  const double body = std::numbers::pi * 0.033 * 0.033 * 0.130;
  EXPECT_GT(m->mesh_volume, body);
  EXPECT_LT(m->mesh_volume, body * 1.3);
  EXPECT_GT(m->hull_volume / m->mesh_volume, 1.0);
  EXPECT_LT(m->hull_volume / m->mesh_volume, 1.2);
  EXPECT_NEAR(m->solid.centroid.head<2>().norm(), 0, 1e-9);
}

// The mug's hull fills the handle's loop and the cup: 4 times its volume. Read from glTF binary
// (through assimp), its convex parts from binary STL.
TEST(ObjectMeshTest, TheMugIsConcaveAndItsPartsAreConvex) {
  std::vector<std::string> parts = {kObjects + "mug_body.stl"};
  for (int k = 0; k < 6; ++k) parts.push_back(kObjects + "mug_handle_" + std::to_string(k) + ".stl");
  const auto m = loadObjectMesh(kObjects + "mug.glb", parts);
  EXPECT_TRUE(m->closed);
  EXPECT_TRUE(m->round);  // the handle covers a few bearings only
  EXPECT_NEAR(m->body_radius, 0.038, 2e-4);
  EXPECT_GT(m->hull_volume / m->mesh_volume, 4.0);
  ASSERT_EQ(m->parts.size(), 7u);
  for (const TriangleMesh& part : m->parts) {
    const MassProperties own = massProperties(part.vertices, part.faces);
    const MassProperties hull = massProperties(part.vertices, convexHullFaces(part, "part"));
    EXPECT_NEAR(hull.volume / own.volume, 1.0, 1e-6);
  }
  // The handle is off to +x: the centre of mass too.
  EXPECT_GT(m->solid.centroid.x(), 0.002);
}

TEST_F(MeshFiles, BadMeshesAreRefusedNamingTheFile) {
  const std::string cube = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n";
  const auto expect = [&](const std::string& path, const std::string& part) {
    const std::string e = errorOf(path);
    EXPECT_NE(e.find(path), std::string::npos) << e;
    EXPECT_NE(e.find(part), std::string::npos) << "expected '" << part << "' in: " << e;
  };
  expect(write("vertices_only.obj", cube), "no triangles");
  expect(write("empty.obj", ""), "is empty");
  expect(write("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n"),
         "not finite");
  expect(write("flat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n"), "is flat");
  expect(write("garbage.stl", "solid x\nthis is not an STL file at all\n"), "has no triangles");
  expect(write("text.glb", "{\"not\": \"a glb\"}"), "cannot be read");
  expect((dir_ / "missing.obj").string(), "not found");
  fs::create_directory(dir_ / "folder.obj");
  expect((dir_ / "folder.obj").string(), "not a regular file");
}

// A Collada box 40 x 60 x 100 in millimetres: its unit applies, and its declared up axis becomes
// graspsim's +z (glTF, always y up, is turned the same way: the bundled mug.glb).
TEST_F(MeshFiles, ColladaUnitsAndUpAxisAreHonoured) {
  const auto dae = [](const std::string& up) {
    return "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">"
           "<asset><unit name=\"millimetre\" meter=\"0.001\"/><up_axis>" + up + "</up_axis></asset>"
           "<library_geometries><geometry id=\"b\"><mesh><source id=\"p\"><float_array id=\"pa\" count=\"24\">"
           "0 0 0 40 0 0 0 60 0 40 60 0 0 0 100 40 0 100 0 60 100 40 60 100</float_array><technique_common>"
           "<accessor source=\"#pa\" count=\"8\" stride=\"3\"><param name=\"X\" type=\"float\"/>"
           "<param name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/></accessor></technique_common>"
           "</source><vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/></vertices>"
           "<triangles count=\"12\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/><p>0 2 3 0 3 1 4 5 7 4 7 6 "
           "0 1 5 0 5 4 2 6 7 2 7 3 0 4 6 0 6 2 1 3 7 1 7 5</p></triangles></mesh></geometry></library_geometries>"
           "<library_visual_scenes><visual_scene id=\"s\"><node id=\"n\"><instance_geometry url=\"#b\"/></node>"
           "</visual_scene></library_visual_scenes><scene><instance_visual_scene url=\"#s\"/></scene></COLLADA>\n";
  };
  const auto z_up = loadObjectMesh(write("z_up.dae", dae("Z_UP")), {});
  EXPECT_TRUE(z_up->bounds.min().isZero(1e-9)) << z_up->bounds.min().transpose();
  EXPECT_TRUE(z_up->bounds.max().isApprox(Eigen::Vector3d(0.04, 0.06, 0.1), 1e-6)) << z_up->bounds.max().transpose();
  EXPECT_TRUE(z_up->closed);
  EXPECT_NEAR(z_up->mesh_volume, 0.04 * 0.06 * 0.1, 1e-9);  // float vertices
  // Written y up, the file's y (60 mm) is the height.
  const auto y_up = loadObjectMesh(write("y_up.dae", dae("Y_UP")), {});
  EXPECT_NEAR(y_up->bounds.sizes().z(), 0.06, 1e-6);
  EXPECT_NEAR(y_up->bounds.sizes().x(), 0.04, 1e-6);
  EXPECT_NEAR(y_up->bounds.sizes().y(), 0.1, 1e-6);
}

TEST_F(MeshFiles, AnOpenMeshIsNotClosedAndMeasuresByItsHull) {
  // A cube without its top face.
  const std::string path =
      write("open_box.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n"
                            "f 1 3 4\nf 1 4 2\nf 1 2 6\nf 1 6 5\nf 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n");
  const auto m = loadObjectMesh(path, {});
  EXPECT_FALSE(m->closed);
  EXPECT_EQ(m->mesh_volume, 0.0);
  EXPECT_NEAR(m->solid.volume, 1.0, 1e-9);
}

// MuJoCo 2.2 compiles a mesh in time quadratic in its hull's vertices (a 189 000-vertex sphere
// took 45 s a compile): above 20 000 the scenario warns. A sphere has every vertex on its hull.
TEST_F(MeshFiles, AMeshWithAHugeHullWarnsThatEveryEpisodeCompilesItSlowly) {
  std::ostringstream obj;
  constexpr int kAround = 206, kRings = 103;  // 206 x 102 + 2 = 21 014 vertices
  obj << "v 0 0 0.04\n";
  for (int i = 1; i < kRings; ++i) {
    for (int j = 0; j < kAround; ++j) {
      const double theta = std::numbers::pi * i / kRings, phi = 2 * std::numbers::pi * j / kAround;
      obj << "v " << 0.04 * std::sin(theta) * std::cos(phi) << ' ' << 0.04 * std::sin(theta) * std::sin(phi) << ' '
          << 0.04 * std::cos(theta) << '\n';
    }
  }
  obj << "v 0 0 -0.04\n";
  const int last = 2 + (kRings - 1) * kAround;  // 1-based
  for (int j = 0; j < kAround; ++j) obj << "f 1 " << 2 + j << ' ' << 2 + (j + 1) % kAround << '\n';
  for (int i = 0; i + 2 < kRings; ++i) {
    for (int j = 0; j < kAround; ++j) {
      const int a = 2 + i * kAround, b = a + kAround, k = (j + 1) % kAround;
      obj << "f " << a + j << ' ' << b + j << ' ' << b + k << "\nf " << a + j << ' ' << b + k << ' ' << a + k << '\n';
    }
  }
  for (int j = 0; j < kAround; ++j) {
    obj << "f " << last - kAround + j << ' ' << last << ' ' << last - kAround + (j + 1) % kAround << '\n';
  }
  const std::string ball = write("ball.obj", obj.str());
  const auto m = loadObjectMesh(ball, {});
  EXPECT_TRUE(m->closed);
  EXPECT_GT(m->largest_hull_vertices, 20000);
  std::string text = graspsim::testing::readText(std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/pick_bottle.yaml");
  const std::string bottle = "../models/objects/bottle.obj";
  ASSERT_NE(text.find(bottle), std::string::npos);
  text.replace(text.find(bottle), bottle.size(), ball);
  const Scenario s = parseScenario(text, std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/pick_ball.yaml");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("warning: 'objects[0].mesh': a convex hull of "), std::string::npos) << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("decimate the mesh"), std::string::npos) << s.warnings[0];
  // The bundled bottle's hull is small and gives no such warning.
  EXPECT_LT(loadObjectMesh(std::string(GRASPSIM_SOURCE_DIR) + "/models/objects/bottle.obj", {})->largest_hull_vertices,
            20000);
}

// ---- scenarios -------------------------------------------------------------------------------

// pick_mug.yaml with `from` replaced by `to`, parsed as if it were in scenarios/ (its paths are
// relative to that folder).
Scenario mugScenario(const std::string& from = "", const std::string& to = "") {
  std::string text = graspsim::testing::readText(std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/pick_mug.yaml");
  if (!from.empty()) {
    const std::size_t at = text.find(from);
    if (at == std::string::npos) throw std::logic_error("no '" + from + "' in pick_mug.yaml");
    text.replace(at, from.size(), to);
  }
  return parseScenario(text, std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/pick_mug_edited.yaml");
}

std::vector<std::string> mugErrors(const std::string& from, const std::string& to) {
  try {
    mugScenario(from, to);
  } catch (const ScenarioError& e) {
    return e.errors();
  }
  return {};
}

bool anyContains(const std::vector<std::string>& lines, const std::vector<std::string>& parts) {
  for (const std::string& l : lines) {
    bool all = true;
    for (const std::string& p : parts) all = all && l.find(p) != std::string::npos;
    if (all) return true;
  }
  return false;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

TEST(MeshScenarioTest, TheBundledMugLoadsWithItsPartsAndDensity) {
  const Scenario s = mugScenario();
  const ObjectSpec& mug = s.objects.at(0);
  EXPECT_EQ(mug.shape, ShapeKind::kMesh);
  ASSERT_TRUE(mug.mesh);
  EXPECT_EQ(mug.mesh->parts.size(), 7u);
  ASSERT_TRUE(mug.density.has_value());
  EXPECT_EQ(mug.density->a, 2300);
  EXPECT_NEAR(mug.height.a, 0.095, 1e-6);
  EXPECT_TRUE(s.warnings.empty()) << joined(s.warnings);
}

TEST(MeshScenarioTest, AConcaveMeshWithoutPartsWarnsWithTheHullRatio) {
  const std::vector<std::string> errors = mugErrors("    collision: [", "    colision: [");
  // An unknown key is an error; the warning is tested on a scenario without the parts.
  EXPECT_TRUE(anyContains(errors, {"unknown key 'objects[0].colision'"})) << joined(errors);
  std::string text = graspsim::testing::readText(std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/pick_mug.yaml");
  // Without its `collision:` list (up to the closing bracket and its line end).
  const std::size_t from = text.find("    collision: [");
  ASSERT_NE(from, std::string::npos);
  text.erase(from, text.find("]\n", from) + 2 - from);
  const Scenario s = parseScenario(text, std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/pick_mug_edited.yaml");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("pick_mug_edited.yaml:"), std::string::npos) << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("warning: 'objects[0].mesh': the mesh collides as its convex hull"), std::string::npos)
      << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("4.3"), std::string::npos) << s.warnings[0];
}

TEST(MeshScenarioTest, BadMeshKeysNameTheKeyAndLine) {
  // The mesh key is line 27 of pick_mug.yaml, the density 32.
  EXPECT_TRUE(anyContains(mugErrors("../models/objects/mug.glb", "../models/objects/no_mug.glb"),
                          {"pick_mug_edited.yaml:27:", "'objects[0].mesh'", "no_mug.glb", "does not exist"}));
  EXPECT_TRUE(anyContains(mugErrors("../models/objects/mug.glb", "../models/objects/mug_handle_0.stl\n    mass: 0.3"),
                          {"'objects[0].mass' or 'objects[0].density'", "exactly one", "both"}));
  EXPECT_TRUE(anyContains(mugErrors("density: 2300", "density: 1e9"), {"pick_mug_edited.yaml:32:", "'objects[0].density'"}));
  EXPECT_TRUE(anyContains(mugErrors("density: 2300", "density: 2300\n    scale: 50"),
                          {"'objects[0].mesh' scaled by 50", "every extent must be in", "millimetres"}));
  EXPECT_TRUE(anyContains(mugErrors("density: 2300", "density: 2300\n    radius: 0.03"),
                          {"'objects[0].radius' is not for shape mesh"}));
  EXPECT_TRUE(anyContains(mugErrors("    shape: mesh\n", "    shape: cylinder\n    radius: 0.03\n    height: 0.1\n"),
                          {"'objects[0].mesh' is only valid for shape mesh"}));
  // A part that is not a mesh: the error names collision[1].
  EXPECT_TRUE(anyContains(mugErrors("../models/objects/mug_handle_0.stl", "../scenarios/pick_mug.yaml"),
                          {"'objects[0].collision[1]'", "pick_mug.yaml", "cannot be read"}));
}

// ---- the compiled scene ----------------------------------------------------------------------

TEST(MeshSceneTest, AMugCollidesThroughItsPartsWithItsOwnFrictionAndMass) {
  const Scenario s = mugScenario();
  const SceneInstance inst = sample(s, 3);
  const ObjectInstance& mug = inst.objects.at(0);
  const auto scene = Scene::compile(inst);
  const mjModel* m = scene->model();
  const int body = scene->ids().object_body[0];
  // Mass from the density and the closed mesh's volume; inertia positive.
  EXPECT_NEAR(m->body_mass[body], 2300 * mug.mesh->mesh_volume, 1e-9);
  for (int k = 0; k < 3; ++k) EXPECT_GT(m->body_inertia[3 * body + k], 0);
  // The visual mesh does not collide; the 7 parts do, each paired with both pads and the table,
  // with the mug's friction.
  int parts = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body) continue;
    if (g == scene->ids().object_geom[0]) {
      EXPECT_EQ(m->geom_contype[g], 0);
      EXPECT_EQ(m->geom_conaffinity[g], 0);
    } else {
      ++parts;
      EXPECT_EQ(m->geom_group[g], 3);  // not drawn
    }
  }
  EXPECT_EQ(parts, 7);
  EXPECT_EQ(m->npair, 7 * 3);
  for (int p = 0; p < m->npair; ++p) EXPECT_EQ(m->pair_friction[5 * p], mug.friction);
  // It rests on the table: stepped for half a second it stays where it was put.
  World world(scene);
  const Eigen::Vector3d start = world.objectPose(0).translation();
  EXPECT_NEAR(start.z(), s.table.height, 1e-9);  // the origin is the mug's bottom
  const ArmVector home = world.armQ();
  for (int i = 0; i < 500; ++i) {
    world.setArmQ(home);  // the arm held at home, unpowered
    mj_step(m, world.data());
  }
  EXPECT_LT((world.objectPose(0).translation() - start).norm(), 0.002);
}

// Copies of a counted mesh draw their own scale; the mesh is scaled in the model.
TEST(MeshSceneTest, ScaleComesFromTheScenarioPerSeed) {
  const Scenario s = mugScenario("density: 2300", "density: 2300\n    scale: {uniform: [0.8, 1.0]}");
  const SceneInstance a = sample(s, 1), b = sample(s, 2);
  EXPECT_NE(a.objects[0].scale, b.objects[0].scale);
  EXPECT_GE(a.objects[0].scale, 0.8);
  EXPECT_LE(a.objects[0].scale, 1.0);
  EXPECT_NEAR(a.objects[0].height, 0.095 * a.objects[0].scale, 1e-8);
  // The model's meshes are scaled: MuJoCo moves a mesh to its own frame, so compare the
  // farthest vertex of the two seeds' visual meshes.
  const auto farthest = [](const Scene& scene) {
    const mjModel* m = scene.model();
    const int mesh = m->geom_dataid[scene.ids().object_geom[0]];
    double r = 0;
    for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
      const float* p = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + v);
      r = std::max(r, std::sqrt(double(p[0]) * p[0] + double(p[1]) * p[1] + double(p[2]) * p[2]));
    }
    return r;
  };
  const auto scene_a = Scene::compile(a), scene_b = Scene::compile(b);
  EXPECT_NEAR(farthest(*scene_a) / farthest(*scene_b), a.objects[0].scale / b.objects[0].scale, 1e-5);
  EXPECT_NEAR(scene_a->model()->body_mass[scene_a->ids().object_body[0]],
              2300 * a.objects[0].mesh->mesh_volume * std::pow(a.objects[0].scale, 3), 1e-9);
}

}  // namespace
}  // namespace graspsim::scenario
