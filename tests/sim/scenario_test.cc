#include "sim/scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

namespace graspsim::sim {
namespace {

namespace fs = std::filesystem;

TEST(DistributionTest, UniformStaysInItsRange) {
  Distribution d{Distribution::Kind::kUniform, 0.025, 0.040, {}};
  std::mt19937_64 rng(7);
  for (int i = 0; i < 1000; ++i) {
    const double v = d.sample(rng);
    EXPECT_GE(v, 0.025);
    EXPECT_LT(v, 0.040);
  }
}

// A small valid scenario; the bad-scenario tests each change one line of it, so the line and
// column numbers in their expectations refer to this text (line 1 is "robot:").
constexpr const char* kValid =
    "robot:\n"                      // 1
    "  model: model.xml\n"          // 2
    "  home: [0, 0, 0, 0, 0, 0]\n"  // 3
    "table:\n"                      // 4
    "  size: [1.0, 1.0]\n"          // 5
    "  center: [0.5, 0.0]\n"        // 6
    "  height: 0.1\n"               // 7
    "objects:\n"                    // 8
    "  - name: can\n"               // 9
    "    shape: cylinder\n"         // 10
    "    radius: 0.03\n"            // 11
    "    height: 0.1\n"             // 12
    "    mass: 0.3\n"               // 13
    "    position: [0.5, 0.0]\n"    // 14
    "task:\n"                       // 15
    "  type: pick\n"                // 16
    "  target: can\n";              // 17

// kValid with the first occurrence of `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = kValid;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

// Each test gets a fresh temporary directory holding a placeholder model file, so that model
// path resolution is tested without the real model.
class ScenarioFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "graspsim_scenario_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    write("model.xml", "<mujoco/>\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path.string();
  }

  std::string file() const { return (dir_ / "bad.yaml").string(); }

  // The errors of `text` parsed as if from dir/bad.yaml (empty when it is valid).
  std::vector<std::string> errorsOf(const std::string& text) const {
    try {
      parseScenario(text, file());
    } catch (const ScenarioError& e) {
      return e.errors();
    }
    return {};
  }

  // Whether `errors` has exactly "FILE:LINE:COLUMN: error: MESSAGE".
  ::testing::AssertionResult hasError(const std::vector<std::string>& errors,
                                      const std::string& line_col, const std::string& message) {
    const std::string expected = file() + ":" + line_col + ": error: " + message;
    for (const std::string& e : errors) {
      if (e == expected) return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "expected\n  " << expected << "\ngot\n"
                                         << joined(errors);
  }

  // Whether some error is at LINE:COLUMN and its message contains every one of `parts`.
  ::testing::AssertionResult hasErrorWith(const std::vector<std::string>& errors,
                                          const std::string& line_col,
                                          const std::vector<std::string>& parts) {
    const std::string prefix = file() + ":" + line_col + ": error: ";
    for (const std::string& e : errors) {
      if (e.rfind(prefix, 0) != 0) continue;
      bool all = true;
      for (const std::string& p : parts) all = all && e.find(p) != std::string::npos;
      if (all) return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "no error at " << line_col << " with the expected "
                                         << "parts; got\n"
                                         << joined(errors);
  }

  fs::path dir_;
};

// ---- loading valid scenarios ---------------------------------------------------------------

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void expectUniform(const Distribution& d, double lo, double hi) {
  EXPECT_EQ(d.kind, Distribution::Kind::kUniform);
  EXPECT_DOUBLE_EQ(d.a, lo);
  EXPECT_DOUBLE_EQ(d.b, hi);
}

void expectFixed(const Distribution& d, double v) {
  EXPECT_EQ(d.kind, Distribution::Kind::kFixed);
  EXPECT_DOUBLE_EQ(d.a, v);
}

// The bundled scenario's text, loaded from a copy of the tree layout in a temp dir (the real
// model may not be in the tree): every field must have the value written in the file.
TEST_F(ScenarioFileTest, BundledScenarioLoadsWithTheValuesInTheFile) {
  write("models/ur5e_gripper.xml", "<mujoco/>\n");
  const std::string path =
      write("scenarios/pick_cylinder.yaml", readFile("scenarios/pick_cylinder.yaml"));
  const Scenario s = loadScenario(path);
  EXPECT_EQ(s.file, path);
  EXPECT_EQ(s.name, "pick_cylinder");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.robot.model, (dir_ / "models" / "ur5e_gripper.xml").string());
  EXPECT_TRUE(fs::path(s.robot.model).is_absolute());
  EXPECT_TRUE(fs::exists(s.robot.model));
  EXPECT_EQ(s.robot.base_position, Eigen::Vector3d::Zero());
  EXPECT_EQ(s.robot.base_yaw_deg, 180.0);
  const std::array<double, 6> home{0, -1.5708, 1.5708, -1.5708, -1.5708, 0};
  EXPECT_EQ(s.robot.home, home);
  EXPECT_EQ(s.gripper.grip_force, 40.0);
  EXPECT_EQ(s.gripper.open_force, 20.0);
  EXPECT_EQ(s.table.size, (std::array<double, 2>{1.1, 1.2}));
  EXPECT_EQ(s.table.center_xy, (std::array<double, 2>{0.35, 0.0}));
  EXPECT_EQ(s.table.height, 0.0);
  expectFixed(s.table.friction, 1.0);

  ASSERT_EQ(s.objects.size(), 1u);
  const ObjectSpec& can = s.objects[0];
  EXPECT_EQ(can.name, "can");
  EXPECT_EQ(can.shape, ShapeKind::kCylinder);
  expectUniform(can.radius, 0.025, 0.040);
  expectUniform(can.height, 0.08, 0.15);
  expectUniform(can.mass, 0.2, 0.4);
  expectUniform(can.friction, 0.8, 1.2);
  expectUniform(can.xy[0], 0.40, 0.60);
  expectUniform(can.xy[1], -0.20, 0.20);
  expectUniform(can.yaw_deg, 0, 360);
  EXPECT_EQ(can.rgba, (std::array<float, 4>{0.85f, 0.25f, 0.20f, 1.0f}));
  EXPECT_EQ(can.radius.loc.str(), path + ":25:13");

  ASSERT_EQ(s.cameras.size(), 1u);
  const CameraSpec& cam = s.cameras[0];
  EXPECT_EQ(cam.name, "front");
  EXPECT_EQ(cam.width, 640);
  EXPECT_EQ(cam.height, 480);
  EXPECT_EQ(cam.fovy_deg, 58.0);
  expectFixed(cam.position[0], 1.1);
  expectFixed(cam.position[1], 0.0);
  expectFixed(cam.position[2], 0.65);
  ASSERT_TRUE(cam.look_at.has_value());
  expectFixed((*cam.look_at)[0], 0.45);
  EXPECT_FALSE(cam.quaternion.has_value());
  EXPECT_EQ(cam.near, 0.1);
  EXPECT_EQ(cam.far, 3.0);
  EXPECT_FALSE(cam.shadows);
  EXPECT_EQ(cam.noise.depth_sigma, 0.0);
  EXPECT_EQ(cam.noise.dropout, 0.0);

  EXPECT_EQ(s.task.target, "can");
  EXPECT_EQ(s.task.approach, 0.10);
  EXPECT_EQ(s.task.lift, 0.15);
  EXPECT_EQ(s.task.hold, 2.0);
  EXPECT_EQ(s.success.min_lift, 0.10);
  EXPECT_EQ(s.success.max_slip, 0.005);
  EXPECT_EQ(s.budgets.sim_time_s, 30.0);
  EXPECT_EQ(s.budgets.wall_time_s, 120.0);
}

TEST(BundledScenarioTest, LoadsFromTheSourceTree) {
  if (!fs::exists("models/ur5e_gripper.xml")) {
    GTEST_SKIP() << "models/ur5e_gripper.xml is not in this tree yet";
  }
  const Scenario s = loadScenario("scenarios/pick_cylinder.yaml");
  EXPECT_TRUE(fs::path(s.robot.model).is_absolute());
  EXPECT_TRUE(fs::exists(s.robot.model));
}

TEST_F(ScenarioFileTest, DefaultsOfOptionalKeys) {
  const Scenario s = parseScenario(kValid, (dir_ / "minimal.yaml").string());
  EXPECT_EQ(s.name, "minimal");  // the file stem
  EXPECT_EQ(s.seed, 0u);
  ASSERT_EQ(s.objects.size(), 1u);
  expectFixed(s.objects[0].friction, 1.0);
  expectFixed(s.objects[0].yaw_deg, 0.0);
  EXPECT_TRUE(s.cameras.empty());
}

TEST_F(ScenarioFileTest, SeedIsAnyNonNegative64BitInteger) {
  const std::string max_seed = std::string("seed: 18446744073709551615\n") + kValid;
  EXPECT_EQ(parseScenario(max_seed, file()).seed, 0xffffffffffffffffull);
  EXPECT_TRUE(hasErrorWith(errorsOf(std::string("seed: -1\n") + kValid), "1:7",
                           {"'seed' must be a non-negative integer"}));
  EXPECT_TRUE(hasErrorWith(errorsOf(std::string("seed: 1.5\n") + kValid), "1:7",
                           {"'seed' must be a non-negative integer"}));
}

TEST_F(ScenarioFileTest, ModelPathIsResolvedRelativeToTheScenarioFile) {
  const std::string path = write("sub/dir/s.yaml", edited("model.xml", "../../model.xml"));
  EXPECT_EQ(loadScenario(path).robot.model, (dir_ / "model.xml").string());
}

TEST_F(ScenarioFileTest, AbsoluteModelPathIsKept) {
  const std::string model = (dir_ / "model.xml").string();
  const std::string path = write("elsewhere/s.yaml", edited("model.xml", model));
  EXPECT_EQ(loadScenario(path).robot.model, model);
}

TEST_F(ScenarioFileTest, BoxSizeFillsSizeXyAndHeight) {
  const Scenario s =
      parseScenario(edited("    shape: cylinder\n    radius: 0.03\n    height: 0.1\n",
                           "    shape: box\n    size: [0.04, {uniform: [0.05, 0.06]}, 0.12]\n"),
                    file());
  const ObjectSpec& box = s.objects[0];
  EXPECT_EQ(box.shape, ShapeKind::kBox);
  expectFixed(box.size_xy[0], 0.04);
  expectUniform(box.size_xy[1], 0.05, 0.06);
  expectFixed(box.height, 0.12);
}

TEST_F(ScenarioFileTest, NormalDistributionAndQuaternionCamera) {
  const Scenario s = parseScenario(
      edited("    mass: 0.3\n", "    mass: {normal: [0.3, 0.01]}\n") +
          "cameras:\n"
          "  - {name: top, resolution: [320, 240], fovy_deg: 45, position: [0.5, 0, 1.5],\n"
          "     quaternion: [0, 2, 0, 0], shadows: true, noise: {depth_sigma: 0.001}}\n",
      file());
  const Distribution& mass = s.objects[0].mass;
  EXPECT_EQ(mass.kind, Distribution::Kind::kNormal);
  EXPECT_DOUBLE_EQ(mass.lo(), 0.27);
  EXPECT_DOUBLE_EQ(mass.hi(), 0.33);
  const CameraSpec& cam = s.cameras[0];
  ASSERT_TRUE(cam.quaternion.has_value());
  EXPECT_FALSE(cam.look_at.has_value());
  EXPECT_DOUBLE_EQ(cam.quaternion->norm(), 1.0);  // normalised
  EXPECT_DOUBLE_EQ(cam.quaternion->x(), 1.0);
  EXPECT_TRUE(cam.shadows);
  EXPECT_EQ(cam.noise.depth_sigma, 0.001);
}

// ---- bad scenarios -------------------------------------------------------------------------

TEST_F(ScenarioFileTest, UnknownKeyListsTheValidKeys) {
  const auto errors = errorsOf(edited("radius:", "radus:"));
  EXPECT_TRUE(hasError(errors, "11:5",
                       "unknown key 'objects[0].radus'; expected one of: name, shape, radius, "
                       "height, mass, friction, position, yaw_deg, color"));
}

TEST_F(ScenarioFileTest, UnknownTopLevelKey) {
  const auto errors = errorsOf(std::string(kValid) + "budget: {sim_time_s: 1}\n");
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_TRUE(hasErrorWith(errors, "18:1", {"unknown key 'budget'", "budgets"}));
}

TEST_F(ScenarioFileTest, WrongTypeNamesKeyAndWhatWasGiven) {
  const auto errors = errorsOf(edited("radius: 0.03", "radius: [0.03]"));
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_TRUE(hasError(errors, "11:13",
                       "'objects[0].radius' must be a number or a distribution, got a sequence"));
}

TEST_F(ScenarioFileTest, StringWhereNumberExpected) {
  const auto errors = errorsOf(edited("mass: 0.3", "mass: heavy"));
  EXPECT_TRUE(hasErrorWith(errors, "13:11", {"'objects[0].mass'", "heavy"}));
  // Quoted numbers are strings.
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("height: 0.1\n", "height: \"0.1\"\n")), "7:11",
                           {"'table.height' must be a plain number"}));
}

TEST_F(ScenarioFileTest, DistributionWherePlainNumberRequired) {
  const auto errors = errorsOf(std::string(kValid) + "gripper: {grip_force: {uniform: [1, 2]}}\n");
  EXPECT_TRUE(hasErrorWith(
      errors, "18:23",
      {"'gripper.grip_force' must be a plain number", "distributions are not allowed"}));
}

TEST_F(ScenarioFileTest, MissingModelFileNamesTheKey) {
  const auto errors = errorsOf(edited("model.xml", "no_such_model.xml"));
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_TRUE(hasErrorWith(errors, "2:10", {"'robot.model'", "no_such_model.xml"}));
}

TEST_F(ScenarioFileTest, NegativeRadius) {
  EXPECT_TRUE(hasError(errorsOf(edited("radius: 0.03", "radius: -0.03")), "11:13",
                       "'objects[0].radius' must be > 0, got -0.03"));
  // A distribution is checked over its whole support.
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("radius: 0.03", "radius: {uniform: [-0.01, 0.03]}")),
                           "11:13", {"'objects[0].radius' must be > 0 over its whole support"}));
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("radius: 0.03", "radius: {normal: [0.03, 0.02]}")),
                           "11:13", {"'objects[0].radius'", "3 sigma"}));
}

TEST_F(ScenarioFileTest, BadDistributionParameters) {
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("mass: 0.3", "mass: {uniform: [0.4, 0.2]}")), "13:11",
                           {"'objects[0].mass.uniform'", "lo <= hi"}));
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("mass: 0.3", "mass: {normal: [0.3, -1]}")), "13:11",
                           {"'objects[0].mass.normal'", "sigma >= 0"}));
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("mass: 0.3", "mass: {gauss: [0.3, 1]}")), "13:12",
                           {"unknown key 'objects[0].mass.gauss'", "uniform, normal"}));
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("mass: 0.3", "mass: {uniform: [0.2]}")), "13:21",
                           {"'objects[0].mass.uniform' must be a list of 2 numbers"}));
}

TEST_F(ScenarioFileTest, ObjectOffTheTable) {
  // Table x in [0, 1], y in [-0.5, 0.5]; the can's radius is 0.03.
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("position: [0.5, 0.0]", "position: [1.2, 0.0]")),
                           "14:15", {"'objects[0].position'", "off the table"}));
  // Inside at the centre, but its footprint overhangs at a corner of the position support.
  EXPECT_TRUE(hasErrorWith(
      errorsOf(edited("position: [0.5, 0.0]", "position: [0.5, {uniform: [-0.2, 0.48]}]")), "14:15",
      {"'objects[0].position'", "off the table"}));
  // The largest radius of its support counts: 0.96 + 0.06 > 1, though 0.96 + 0.01 fits.
  std::string wide = edited("radius: 0.03", "radius: {uniform: [0.01, 0.06]}");
  wide.replace(wide.find("[0.5, 0.0]"), 10, "[0.96, 0.0]");
  EXPECT_TRUE(hasErrorWith(errorsOf(wide), "14:15", {"'objects[0].position'", "off the table"}));
  // A box's footprint is its half-diagonal: at x = 0.94 its half-width 0.05 fits, but not its
  // half-diagonal 0.0707 (the table ends at x = 1). Lines shift up by one: position is line 13.
  std::string box = edited("    shape: cylinder\n    radius: 0.03\n    height: 0.1\n",
                           "    shape: box\n    size: [0.1, 0.1, 0.1]\n");
  box.replace(box.find("[0.5, 0.0]"), 10, "[0.94, 0.0]");
  EXPECT_TRUE(hasErrorWith(errorsOf(box), "13:15", {"'objects[0].position'", "off the table"}));
  box.replace(box.find("[0.94, 0.0]"), 11, "[0.92, 0.0]");
  EXPECT_TRUE(errorsOf(box).empty()) << joined(errorsOf(box));
}

TEST_F(ScenarioFileTest, MissingRequiredKeyNamesKeyAtTheMap) {
  const auto errors = errorsOf(edited("    mass: 0.3\n", ""));
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_TRUE(hasError(errors, "9:5", "missing required key 'objects[0].mass'"));
  EXPECT_TRUE(hasError(errorsOf(edited("  target: can\n", "")), "16:3",
                       "missing required key 'task.target'"));
  std::string no_robot = kValid;
  no_robot.erase(0, no_robot.find("table:"));
  EXPECT_TRUE(hasError(errorsOf(no_robot), "1:1", "missing required key 'robot'"));
}

TEST_F(ScenarioFileTest, UnknownTaskTypeListsTheValidOnes) {
  const auto errors = errorsOf(edited("type: pick", "type: place"));
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_TRUE(
      hasError(errors, "16:9", "unknown task type 'place' in 'task.type'; expected one of: pick"));
}

TEST_F(ScenarioFileTest, TargetNamingNoObject) {
  const auto errors = errorsOf(edited("target: can", "target: cup"));
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_TRUE(hasError(errors, "17:11", "'task.target' names no object: 'cup'; objects are: can"));
}

TEST_F(ScenarioFileTest, YamlSyntaxErrorIsOneErrorWithItsPosition) {
  const auto errors = errorsOf(edited("0, 0, 0]", "0, 0, 0]]"));
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_TRUE(hasErrorWith(errors, "3:27", {"YAML syntax error"}));
}

TEST_F(ScenarioFileTest, AllErrorsOfAFileAreReportedInFileOrder) {
  std::string text = edited("type: pick", "type: place");
  text.replace(text.find("mass: 0.3"), 9, "mass: -0.3");
  text.replace(text.find("  height: 0.1"), 13, "  heigth: 0.1");
  try {
    parseScenario(text, file());
    FAIL() << "no ScenarioError";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.errors().size(), 3u) << e.what();
    EXPECT_EQ(e.errors()[0].rfind(file() + ":7:3: error: unknown key 'table.heigth'", 0), 0u);
    EXPECT_EQ(e.errors()[1], file() + ":13:11: error: 'objects[0].mass' must be > 0, got -0.3");
    EXPECT_EQ(e.errors()[2].rfind(file() + ":16:9: error: unknown task type 'place'", 0), 0u);
    EXPECT_EQ(std::string(e.what()), e.errors()[0] + "\n" + e.errors()[1] + "\n" + e.errors()[2]);
  }
}

TEST_F(ScenarioFileTest, ShapeSpecificKeys) {
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("    shape: cylinder\n", "    shape: box\n")), "11:5",
                           {"'objects[0].radius' is only valid for shape cylinder"}));
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("    radius: 0.03\n",
                                           "    radius: 0.03\n    size: "
                                           "[1, 1, 1]\n")),
                           "12:5", {"'objects[0].size' is only valid for shape box"}));
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("shape: cylinder", "shape: sphere")), "10:12",
                           {"'objects[0].shape' must be one of: cylinder, box"}));
}

TEST_F(ScenarioFileTest, DuplicateNamesAndKeys) {
  const std::string two = edited("task:",
                                 "  - {name: can, shape: cylinder, radius: 0.03, "
                                 "height: 0.1, mass: 0.3, position: [0.2, 0.2]}\ntask:");
  EXPECT_TRUE(hasErrorWith(errorsOf(two), "15:12",
                           {"'objects[1].name' 'can' is already used by objects[0]"}));
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("    mass: 0.3\n", "    mass: 0.3\n    mass: 0.4\n")),
                           "14:5", {"duplicate key 'objects[0].mass'"}));
}

TEST_F(ScenarioFileTest, CameraErrors) {
  const std::string base = std::string(kValid) +
                           "cameras:\n  - name: c\n    resolution: [64, 48]\n"
                           "    fovy_deg: 60\n    position: [1, 0, 1]\n";
  // Line 19 is "  - name: c"; the camera map starts at 19:5.
  EXPECT_TRUE(
      hasErrorWith(errorsOf(base), "19:5", {"exactly one of look_at, quaternion", "neither"}));
  EXPECT_TRUE(hasErrorWith(
      errorsOf(base + "    look_at: [0, 0, 0]\n    quaternion: [1, 0, 0, 0]\n"), "19:5",
      {"'cameras[0]' must give exactly one of look_at, quaternion; got both"}));
  EXPECT_TRUE(hasErrorWith(errorsOf(base + "    quaternion: [0, 0, 0, 0]\n"), "23:17",
                           {"'cameras[0].quaternion' must have a non-zero norm"}));
  EXPECT_TRUE(hasErrorWith(errorsOf(base + "    look_at: [1, 0, 1]\n"), "23:14",
                           {"'cameras[0].look_at' can coincide"}));
  std::string looking = base + "    look_at: [0, 0, 0]\n";
  EXPECT_TRUE(errorsOf(looking).empty()) << joined(errorsOf(looking));
  EXPECT_TRUE(hasErrorWith(errorsOf(looking + "    near: 2\n    far: 1\n"), "25:10",
                           {"'cameras[0].far' must be greater than near"}));
  EXPECT_TRUE(hasErrorWith(errorsOf(looking + "    noise: {dropout: 1.0}\n"), "24:22",
                           {"'cameras[0].noise.dropout' must be in [0, 1), got 1"}));
  EXPECT_TRUE(hasErrorWith(errorsOf(looking + "    shadows: maybe\n"), "24:14",
                           {"'cameras[0].shadows' must be true or false"}));
  looking.replace(looking.find("fovy_deg: 60"), 12, "fovy_deg: 180");
  EXPECT_TRUE(
      hasError(errorsOf(looking), "21:15", "'cameras[0].fovy_deg' must be in (0, 180), got 180"));
}

TEST_F(ScenarioFileTest, UnreadableFileNamesTheFile) {
  const std::string missing = (dir_ / "missing.yaml").string();
  try {
    loadScenario(missing);
    FAIL() << "no ScenarioError";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.errors().size(), 1u);
    EXPECT_NE(e.errors()[0].find(missing), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadScenario(dir_.string()), ScenarioError);  // a directory
}

// Garbage in every position of the valid file: only ScenarioError may come out, never a crash
// or another exception (yaml-cpp conversions must all be caught and reported).
TEST_F(ScenarioFileTest, GarbageNeverEscapesAsAnotherException) {
  const std::vector<std::string> junk = {"",       "~",      "[]",     "{}",   "[1, [2]]",
                                         "{a: 1}", "\"x\"",  "-1e999", ".nan", "0x10",
                                         "true",   "*alias", "&a 3"};
  std::istringstream lines(kValid);
  std::vector<std::string> all;
  for (std::string l; std::getline(lines, l);) all.push_back(l);
  for (size_t i = 0; i < all.size(); ++i) {
    const size_t colon = all[i].find(':');
    for (const std::string& j : junk) {
      std::string text;
      for (size_t k = 0; k < all.size(); ++k) {
        text += (k == i ? all[k].substr(0, colon + 1) + " " + j : all[k]) + "\n";
      }
      try {
        parseScenario(text, file());
      } catch (const ScenarioError&) {
      } catch (const std::exception& e) {
        ADD_FAILURE() << "line " << i + 1 << " = '" << j << "': " << e.what();
      }
    }
  }
  for (const char* doc :
       {"", "42", "[1, 2]", "robot: 5", "objects: {a: 1}", "? [a]\n: 1\n", "--- \n...\n", "\t"}) {
    EXPECT_THROW(parseScenario(doc, file()), ScenarioError) << doc;
  }
}

// ---- sampling ------------------------------------------------------------------------------

constexpr const char* kFiveObjects = R"(name: five
robot: {model: model.xml, home: [0, 0, 0, 0, 0, 0]}
table: {size: [1.0, 1.0], center: [0.5, 0.0], height: 0.2, friction: {uniform: [0.5, 1.5]}}
objects:
  - {name: a, shape: cylinder, radius: {uniform: [0.02, 0.04]}, height: {uniform: [0.05, 0.15]},
     mass: {normal: [0.3, 0.05]}, friction: {uniform: [0.8, 1.2]},
     position: [{uniform: [0.1, 0.9]}, {uniform: [-0.4, 0.4]}], yaw_deg: {uniform: [10, 80]}}
  - {name: b, shape: cylinder, radius: 0.03, height: 0.1, mass: 0.2,
     position: [{normal: [0.5, 0.1]}, {normal: [0.0, 0.1]}], yaw_deg: {uniform: [10, 80]}}
  - {name: c, shape: cylinder, radius: {normal: [0.03, 0.003]}, height: 0.1, mass: 0.2,
     position: [{uniform: [0.1, 0.9]}, {uniform: [-0.4, 0.4]}], yaw_deg: {normal: [45, 10]}}
  - {name: d, shape: box, size: [{uniform: [0.03, 0.06]}, {normal: [0.05, 0.005]}, 0.08],
     mass: 0.5, position: [{uniform: [0.1, 0.9]}, {uniform: [-0.4, 0.4]}],
     yaw_deg: {uniform: [10, 80]}}
  - {name: e, shape: box, size: [0.05, 0.05, {uniform: [0.05, 0.1]}], mass: 0.5,
     position: [{uniform: [0.1, 0.9]}, {uniform: [-0.4, 0.4]}], yaw_deg: 30}
cameras:
  - {name: front, resolution: [640, 480], fovy_deg: 58,
     position: [{uniform: [1.0, 1.2]}, {normal: [0, 0.05]}, 0.65], look_at: [0.5, 0, 0.2]}
  - {name: top, resolution: [320, 240], fovy_deg: 45, position: [0.5, 0, 1.5],
     quaternion: [0, 1, 0, 0]}
task: {type: pick, target: c}
)";

class SampleTest : public ScenarioFileTest {
 protected:
  void SetUp() override {
    ScenarioFileTest::SetUp();
    scenario_ = parseScenario(kFiveObjects, (dir_ / "five.yaml").string());
  }
  Scenario scenario_;
};

void expectSameInstance(const SceneInstance& a, const SceneInstance& b) {
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.table_friction, b.table_friction);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i) {
    const ObjectInstance& x = a.objects[i];
    const ObjectInstance& y = b.objects[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.shape, y.shape);
    EXPECT_EQ(x.radius, y.radius);
    EXPECT_EQ(x.size, y.size);
    EXPECT_EQ(x.height, y.height);
    EXPECT_EQ(x.mass, y.mass);
    EXPECT_EQ(x.friction, y.friction);
    EXPECT_EQ(x.X_WO.matrix(), y.X_WO.matrix());
    EXPECT_EQ(x.rgba, y.rgba);
  }
  ASSERT_EQ(a.cameras.size(), b.cameras.size());
  for (size_t i = 0; i < a.cameras.size(); ++i) {
    EXPECT_EQ(a.cameras[i].name, b.cameras[i].name);
    EXPECT_EQ(a.cameras[i].X_WC.matrix(), b.cameras[i].X_WC.matrix());
  }
}

TEST_F(SampleTest, SameSeedGivesIdenticalInstances) {
  for (uint64_t seed : {0ull, 1ull, 42ull, 0xffffffffffffffffull}) {
    expectSameInstance(sample(scenario_, seed), sample(scenario_, seed));
  }
}

TEST_F(SampleTest, DifferentSeedsDiffer) {
  const SceneInstance a = sample(scenario_, 1);
  // Seeds differing only in the high 32 bits must differ too: both halves seed the engine.
  for (uint64_t other : {2ull, 1ull + (1ull << 32)}) {
    const SceneInstance b = sample(scenario_, other);
    EXPECT_NE(a.table_friction, b.table_friction) << other;
    EXPECT_NE(a.objects[0].X_WO.translation(), b.objects[0].X_WO.translation()) << other;
    EXPECT_NE(a.cameras[0].X_WC.matrix(), b.cameras[0].X_WC.matrix()) << other;
  }
}

void expectWithin(double v, const Distribution& d, const std::string& what) {
  EXPECT_GE(v, d.lo()) << what;
  EXPECT_LE(v, d.hi()) << what;
}

double yawDeg(const Eigen::Isometry3d& X) {
  const double deg = std::atan2(X.linear()(1, 0), X.linear()(0, 0)) * 180.0 / std::numbers::pi;
  return deg < 0 ? deg + 360.0 : deg;
}

TEST_F(SampleTest, EveryDrawnValueIsWithinItsDistribution) {
  for (uint64_t seed = 0; seed < 200; ++seed) {
    const SceneInstance inst = sample(scenario_, seed);
    expectWithin(inst.table_friction, scenario_.table.friction, "table friction");
    for (size_t i = 0; i < inst.objects.size(); ++i) {
      const ObjectSpec& spec = scenario_.objects[i];
      const ObjectInstance& o = inst.objects[i];
      if (spec.shape == ShapeKind::kCylinder) {
        expectWithin(o.radius, spec.radius, spec.name + " radius");
      } else {
        expectWithin(o.size.x(), spec.size_xy[0], spec.name + " size x");
        expectWithin(o.size.y(), spec.size_xy[1], spec.name + " size y");
        EXPECT_EQ(o.size.z(), o.height);
      }
      expectWithin(o.height, spec.height, spec.name + " height");
      expectWithin(o.mass, spec.mass, spec.name + " mass");
      expectWithin(o.friction, spec.friction, spec.name + " friction");
      expectWithin(o.X_WO.translation().x(), spec.xy[0], spec.name + " x");
      expectWithin(o.X_WO.translation().y(), spec.xy[1], spec.name + " y");
      EXPECT_NEAR(yawDeg(o.X_WO), std::clamp(yawDeg(o.X_WO), spec.yaw_deg.lo(), spec.yaw_deg.hi()),
                  1e-9)
          << spec.name << " yaw";
    }
    const Eigen::Vector3d eye = inst.cameras[0].X_WC.translation();
    expectWithin(eye.x(), scenario_.cameras[0].position[0], "camera x");
    expectWithin(eye.y(), scenario_.cameras[0].position[1], "camera y");
    EXPECT_EQ(eye.z(), 0.65);
  }
}

TEST_F(SampleTest, ObjectsStandUprightOnTheTableWithoutOverlap) {
  const TableSpec& t = scenario_.table;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    const SceneInstance inst = sample(scenario_, seed);
    ASSERT_EQ(inst.objects.size(), 5u);
    std::vector<std::pair<Eigen::Vector2d, double>> footprints;
    for (const ObjectInstance& o : inst.objects) {
      const Eigen::Vector3d p = o.X_WO.translation();
      EXPECT_DOUBLE_EQ(p.z(), t.height + o.height / 2) << o.name;
      EXPECT_NEAR((o.X_WO.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(),
                  0.0, 1e-12)
          << o.name;
      const double r =
          o.shape == ShapeKind::kCylinder ? o.radius : 0.5 * std::hypot(o.size.x(), o.size.y());
      EXPECT_LE(std::abs(p.x() - t.center_xy[0]) + r, t.size[0] / 2) << o.name << " seed " << seed;
      EXPECT_LE(std::abs(p.y() - t.center_xy[1]) + r, t.size[1] / 2) << o.name << " seed " << seed;
      for (const auto& [c, other_r] : footprints) {
        EXPECT_GE((c - p.head<2>()).norm(), r + other_r + 0.005) << o.name << " seed " << seed;
      }
      footprints.emplace_back(p.head<2>(), r);
    }
  }
}

// A Scenario built in code skips validation; draws off the table must still be redrawn.
TEST(SampleUnvalidatedTest, DrawsOffTheTableAreRejected) {
  Scenario s;
  s.table.size = {1.0, 1.0};
  s.table.center_xy = {0.5, 0.0};
  ObjectSpec& o = s.objects.emplace_back();
  o.name = "can";
  o.radius = Distribution::fixed(0.05);
  o.height = Distribution::fixed(0.1);
  o.xy = {Distribution{Distribution::Kind::kUniform, -1.0, 2.0, {}},
          Distribution{Distribution::Kind::kNormal, 0.0, 1.0, {}}};
  for (uint64_t seed = 0; seed < 100; ++seed) {
    const Eigen::Vector3d p = sample(s, seed).objects[0].X_WO.translation();
    EXPECT_GE(p.x(), 0.05);
    EXPECT_LE(p.x(), 0.95);
    EXPECT_LE(std::abs(p.y()), 0.45);
  }
}

TEST_F(SampleTest, TargetIndexNamesTheTaskTarget) {
  const SceneInstance inst = sample(scenario_, 3);
  EXPECT_EQ(inst.scenario, &scenario_);
  EXPECT_EQ(inst.targetIndex(), 2);
  EXPECT_EQ(inst.objects[2].name, "c");
}

TEST_F(ScenarioFileTest, SampleErrorWhenObjectsCannotFit) {
  // Ten cans of 0.1 m diameter on a 0.3 m square table: at most a few fit.
  std::string text =
      "robot: {model: model.xml, home: [0, 0, 0, 0, 0, 0]}\n"
      "table: {size: [0.3, 0.3], center: [0, 0]}\n"
      "objects:\n";
  for (int i = 0; i < 10; ++i) {
    text += "  - {name: can" + std::to_string(i) +
            ", shape: cylinder, radius: 0.05, height: 0.1,"
            " mass: 0.2, position: [{uniform: [-0.09, 0.09]}, {uniform: [-0.09, 0.09]}]}\n";
  }
  text += "task: {type: pick, target: can0}\n";
  const Scenario s = parseScenario(text, file());
  try {
    sample(s, 5);
    FAIL() << "no SampleError";
  } catch (const SampleError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file()), std::string::npos) << what;
    EXPECT_NE(what.find("'can"), std::string::npos) << what;
  }
}

// ---- cameras -------------------------------------------------------------------------------

void expectRotation(const Eigen::Matrix3d& R) {
  EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
}

TEST(LookAtTest, OpticalAxisPointsAtTheTargetAndImageIsUpright) {
  const Eigen::Vector3d eye(1.1, 0.0, 0.65), target(0.45, 0.0, 0.0);
  const Eigen::Matrix3d R = lookAtRotation(eye, target);
  expectRotation(R);
  EXPECT_NEAR((R.col(2) - (target - eye).normalized()).norm(), 0.0, 1e-12);
  EXPECT_LT(R.col(1).z(), 0.0);           // image y (down) has world-down component
  EXPECT_NEAR(R.col(0).z(), 0.0, 1e-12);  // image x is horizontal: no roll
  // Looking along -x from +x, image right is world +y.
  EXPECT_NEAR((R.col(0) - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
}

TEST(LookAtTest, StraightDownHasAWellDefinedFrame) {
  const Eigen::Matrix3d R = lookAtRotation({0.5, 0, 1.0}, {0.5, 0, 0});
  expectRotation(R);
  EXPECT_NEAR((R.col(2) + Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((-R.col(1) - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);  // image up = world +x
}

TEST_F(SampleTest, CameraFramesFromLookAtAndQuaternion) {
  const SceneInstance inst = sample(scenario_, 11);
  const CameraInstance& front = inst.cameras[0];
  expectRotation(front.X_WC.linear());
  const Eigen::Vector3d target(0.5, 0, 0.2);
  const Eigen::Vector3d in_camera = front.X_WC.inverse() * target;
  EXPECT_NEAR(in_camera.x(), 0.0, 1e-12);
  EXPECT_NEAR(in_camera.y(), 0.0, 1e-12);
  EXPECT_GT(in_camera.z(), 0.0);
  EXPECT_LT(front.X_WC.linear().col(1).z(), 0.0);
  EXPECT_EQ(front.width, 640);
  const CameraInstance& top = inst.cameras[1];
  EXPECT_TRUE(top.X_WC.linear().isApprox(Eigen::Quaterniond(0, 1, 0, 0).toRotationMatrix(), 1e-12));
  EXPECT_EQ(top.X_WC.translation(), Eigen::Vector3d(0.5, 0, 1.5));
}

}  // namespace
}  // namespace graspsim::sim
