#include "scenario/scenario.h"


#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include "common/seeds.h"
#include "common/yaml_diagnostics.h"
#include "scenario/perception_checks.h"
#include "scenario/sample.h"
#include "support/files.h"

namespace graspsim::scenario {

using common::Distribution;
using common::SeedStream;
using common::deriveSeed;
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
class ScenarioFileTest : public graspsim::testing::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    write("model.xml", "<mujoco/>\n");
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

};

// ---- loading valid scenarios ---------------------------------------------------------------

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
      write("scenarios/pick_cylinder.yaml", graspsim::testing::readText("scenarios/pick_cylinder.yaml"));
  const Scenario s = loadScenario(path);
  EXPECT_EQ(s.file, path);
  EXPECT_EQ(s.name, "pick_cylinder");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.robot.model, (dir_ / "models" / "ur5e_gripper.xml").string());
  EXPECT_TRUE(fs::path(s.robot.model).is_absolute());
  EXPECT_TRUE(fs::exists(s.robot.model));
  EXPECT_EQ(s.robot.base_position, Eigen::Vector3d::Zero());
  EXPECT_EQ(s.robot.base_yaw_deg, 180.0);
  const std::vector<double> home{0, -1.5708, 1.5708, -1.5708, -1.5708, 0};
  EXPECT_EQ(s.robot.home, home);
  EXPECT_EQ(s.gripper.grip_force, 40.0);
  EXPECT_EQ(s.gripper.open_force, 20.0);
  EXPECT_EQ(s.table.size, (std::array<double, 2>{1.1, 1.2}));
  EXPECT_EQ(s.table.center_xy, (std::array<double, 2>{0.35, 0.0}));
  EXPECT_EQ(s.table.height, 0.0);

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
  EXPECT_EQ(can.radius.loc.str(), path + ":24:13");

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
  EXPECT_EQ(s.task.type, TaskType::kPick);
  EXPECT_EQ(s.task.approach_min, 0.10);
  EXPECT_EQ(s.task.approach_max, 0.15);
  EXPECT_EQ(s.task.lift, 0.15);
  EXPECT_EQ(s.task.hold, 2.0);
  EXPECT_EQ(s.task.retries, 2);
  EXPECT_EQ(s.task.planning_timeout_s, 10.0);
  EXPECT_FALSE(s.task.place.has_value());
  EXPECT_TRUE(s.task.stages.empty());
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
                       "height, mass, friction, position, yaw_deg, color, count"));
}

TEST_F(ScenarioFileTest, TableFrictionIsRejectedWithWhereFrictionLives) {
  const auto errors = errorsOf(edited("  height: 0.1\n", "  height: 0.1\n  friction: 1.0\n"));
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_TRUE(hasErrorWith(errors, "8:3", {"'table.friction' is not a table setting",
                                         "an object's 'friction' is the friction of its contacts with the table and the pads"}));
}

TEST_F(ScenarioFileTest, UnknownTopLevelKey) {
  const auto errors = errorsOf(std::string(kValid) + "budget: {sim_time_s: 1}\n");
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_TRUE(hasErrorWith(errors, "18:1", {"unknown key 'budget'", "budgets"}));
}

// yaml-cpp 0.7's LoadAll loops and allocates without end at a ',' that no value can start with
// (found by fuzz/scenario_fuzz: at a line's start, after a closed flow, after a dedent, after a
// tag); graspsim reads at most two documents and names the token.
TEST_F(ScenarioFileTest, AStrayCommaIsASyntaxErrorNotAHang) {
  EXPECT_TRUE(hasErrorWith(errorsOf(", 0.0, 0.65]"), "1:1", {"a ',' outside [ ] or { }"}));
  EXPECT_TRUE(hasErrorWith(errorsOf("# c\n\n  ,\n"), "3:3", {"a ',' outside [ ] or { }"}));
  EXPECT_TRUE(hasErrorWith(errorsOf(std::string(kValid) + "...\n,\n"), "19:1", {"a ',' outside [ ] or { }"}));
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("    mass: 0.3\n", "    mass: 0.3\n  , yaw_deg: 180}\n")), "14:3",
                           {"YAML syntax error: end of map not found"}));  // after a dedent
  EXPECT_TRUE(hasErrorWith(errorsOf(" {a: 1}, b\nc:\n"), "1:8", {"a ',' outside [ ] or { }"}));
  EXPECT_TRUE(hasErrorWith(errorsOf("\n!o,"), "2:3", {"a ',' outside [ ] or { }"}));  // after a tag
  EXPECT_TRUE(hasErrorWith(errorsOf(std::string(kValid) + "...\nname: other\n"), "19:1", {"text after the end"}));
  // Commas in flow collections (also at a line's start), plain scalars, strings and comments are fine.
  EXPECT_EQ(common::yaml::loadOneDocument("message: hello, world\nx: a ,b\n")["x"].as<std::string>(), "a ,b");
  const YAML::Node flows = common::yaml::loadOneDocument("x: [1\n  , 2]\ny: {a: 1\n , b: 2}\nz: 'a\n, b' # ,\n");
  EXPECT_EQ(flows["x"].size(), 2u);
  EXPECT_EQ(flows["y"]["b"].as<int>(), 2);
  EXPECT_EQ(flows["z"].as<std::string>(), "a , b");
}

// A second document after a valid scenario was silently ignored (issue 16).
TEST_F(ScenarioFileTest, ASecondYamlDocumentIsAnError) {
  const auto errors = errorsOf(std::string(kValid) + "---\nname: other\n");
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_TRUE(hasErrorWith(errors, "18:1", {"a second YAML document ('---')"}));  // at the '---'
}

// Only regular files are read: a FIFO without a writer would block the open, a directory gave
// an internal error before (issue 16).
TEST_F(ScenarioFileTest, OnlyRegularFilesAreRead) {
  const auto message = [](const std::string& path) {
    try {
      loadScenario(path);
    } catch (const ScenarioError& e) {
      return joined(e.errors());
    }
    return std::string("loaded");
  };
  const std::string fifo = (dir_ / "fifo.yaml").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(message(fifo).find("fifo.yaml: error: not a regular file"), std::string::npos) << message(fifo);
  EXPECT_NE(message(dir_.string()).find(": error: not a regular file"), std::string::npos);
  EXPECT_NE(message("/dev/zero").find("/dev/zero: error: not a regular file"), std::string::npos);
  EXPECT_NE(message((dir_ / "none.yaml").string()).find("none.yaml: error: no such scenario file"), std::string::npos);
}

// Values that passed validation and then failed in MuJoCo, or sent the planner into a search it
// could not finish (issue 16), are refused with their line.
TEST_F(ScenarioFileTest, NonsenseNumbersAreRefusedAtValidation) {
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("radius: 0.03", "radius: 1e-300")), "11:13", {"must be in [0.001, 1]"}));
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("mass: 0.3", "mass: 1e-12")), "13:11", {"must be in [0.001, 100]"}));
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("  height: 0.1\n", "  height: 1e9\n")), "7:11", {"must be in [-10, 10]"}));
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("  home:", "  base: {yaw_deg: 1e308}\n  home:")), "3:19",
                           {"'robot.base.yaw_deg' must be in [-720, 720]"}));
  // The base inside the table's footprint and below its top.
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("  home:", "  base: {position: [0.5, 0, 0]}\n  home:")), "2:3",
                           {"the robot base at z = 0 m is below the table top (z = 0.1 m)"}));
  EXPECT_TRUE(errorsOf(edited("  home:", "  base: {position: [0.5, 0, 0.1]}\n  home:")).empty());
}

// robot.gains: both lists, one gain per arm joint, stiffness > 0 and damping >= 0, each error at
// its line; without them the lists stay empty (the controller's built-in gains).
TEST_F(ScenarioFileTest, JointGainsAreOnePerJointAndBounded) {
  EXPECT_TRUE(parseScenario(kValid, file()).robot.kp.empty());
  const std::string gains = "  gains: {kp: [4000, 4000, 3000, 800, 800, 500], kd: [160, 160, 110, 20, 20, 0]}\n";
  const Scenario s = parseScenario(edited("table:\n", gains + "table:\n"), file());
  EXPECT_EQ(s.robot.kp, (std::vector<double>{4000, 4000, 3000, 800, 800, 500}));
  EXPECT_EQ(s.robot.kd, (std::vector<double>{160, 160, 110, 20, 20, 0}));
  const auto bad = [&](const std::string& line) { return errorsOf(edited("table:\n", line + "\ntable:\n")); };
  EXPECT_TRUE(hasErrorWith(bad("  gains: {kp: [1, 1, 1, 1, 1, 1, 1], kd: [1, 1, 1, 1, 1, 1]}"), "4:15",
                           {"'robot.gains.kp' must give one gain per arm joint: 7 values for the 6 joints"}));
  EXPECT_TRUE(hasErrorWith(bad("  gains: {kp: [1, 1, 1, 1, 1, 1]}"), "4:10", {"'robot.gains.kd'"}));
  EXPECT_TRUE(hasErrorWith(bad("  gains: {kp: [1, 1, 0, 1, 1, 1], kd: [1, 1, 1, 1, 1, 1]}"), "4:22",
                           {"'robot.gains.kp[2]' must be"}));
  EXPECT_TRUE(hasErrorWith(bad("  gains: {kp: [1, 1, 1, 1, 1, 1], kd: [1, 1, 1, 1, 1, -1]}"), "4:55",
                           {"'robot.gains.kd[5]' must be"}));
  EXPECT_TRUE(hasErrorWith(bad("  gains: {kp: [1, 1, 1, 1, 1, 1], kd: [1, 1, 1, 1, 1, 1], ki: [1]}"), "4:59",
                           {"ki"}));
}

// An unclosed quote swallowed the rest of the file and gave only "missing required key"
// errors (issue 16); the error now points at the quote.
TEST_F(ScenarioFileTest, AnUnclosedQuoteIsNamed) {
  const auto errors = errorsOf(edited("name: can", "name: \"can"));
  EXPECT_TRUE(hasErrorWith(errors, "9:11", {"'objects[0].name': this quoted string runs on to line",
                                            "is its closing quote missing?"}))
      << joined(errors);
  EXPECT_TRUE(errorsOf(edited("name: can", "name: 'can'")).empty());  // a quoted name is fine
}

TEST_F(ScenarioFileTest, NamesAreIdentifiersAndLongValuesAreNotEchoed) {
  for (const char* bad : {"\"can\\\"x\"", "'a b'", "'<b>'", "'../up'", "'9lives'"}) {
    EXPECT_TRUE(hasErrorWith(errorsOf(edited("name: can", std::string("name: ") + bad)), "9:11",
                             {"'objects[0].name' must be a name"}))
        << bad;
  }
  EXPECT_TRUE(errorsOf(edited("name: can\n", "name: can_2.b-c\n") + "").size() > 0);  // the target is 'can'
  const std::string huge(10 << 20, '7');
  const auto errors = errorsOf("seed: " + huge + "x\n" + kValid);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_LT(errors[0].size(), 400u);
  EXPECT_NE(errors[0].find("(10485761 characters)"), std::string::npos) << errors[0].substr(0, 300);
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
                       "'objects[0].radius' must be in [0.001, 1], got -0.03"));
  // A distribution is checked over its whole support.
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("radius: 0.03", "radius: {uniform: [-0.01, 0.03]}")),
                           "11:13", {"'objects[0].radius' must be in [0.001, 1] over its whole support"}));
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
      hasError(errors, "16:9",
               "unknown task type 'place' in 'task.type'; expected one of: pick, pick_place, "
               "custom"));
}

// A target perception cannot find is refused before any episode: too flat to stand out of the
// table cut, coloured like another object, or able to stand outside the camera's view.
TEST_F(ScenarioFileTest, ATargetPerceptionCannotFindIsRefused) {
  // The episodes that perceive check it (the oracle needs none of it): the file itself is valid.
  const auto errorsOf = [&](const std::string& text) {
    std::vector<std::string> errors = this->errorsOf(text);
    if (errors.empty()) errors = targetPerceptionErrors(parseScenario(text, file()));
    return errors;
  };
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("    height: 0.1\n", "    height: 0.02\n")), "9:5",
                           {"the target 'can' may be 20 mm tall", "15 mm of the table top"}));
  // A second object of the target's colour at another brightness.
  const std::string twin = edited("task:\n",
                                  "  - {name: twin, shape: box, size: [0.05, 0.05, 0.1], mass: 0.3, position: [0.2, 0.3],\n"
                                  "     color: [0.5, 0.125, 0.125, 1]}\n"
                                  "task:\n");
  EXPECT_TRUE(hasErrorWith(errorsOf(twin), "9:5", {"the target 'can' has nearly the colour of object 'twin'"}));
  std::string green = twin;
  green.replace(green.find("[0.5, 0.125, 0.125, 1]"), 22, "[0.2, 0.7, 0.3, 1]    ");
  EXPECT_TRUE(errorsOf(green).empty()) << joined(errorsOf(green));

  const std::string camera = "cameras:\n"          // 18
                             "  - name: side\n"    // 19
                             "    resolution: [640, 480]\n"
                             "    fovy_deg: 58\n"
                             "    position: [0.5, -1.0, 0.4]\n"
                             "    look_at: [0.5, 0.0, 0.1]\n";
  EXPECT_TRUE(errorsOf(std::string(kValid) + camera).empty()) << joined(errorsOf(std::string(kValid) + camera));
  std::string away = std::string(kValid) + camera;
  away.replace(away.find("[0.5, 0.0, 0.1]"), 15, "[2.5, -1.0, 0.1]");
  EXPECT_TRUE(hasErrorWith(errorsOf(away), "19:5", {"may stand outside the view of camera 'side'", "behind the camera"}));
  std::string narrow = std::string(kValid) + camera;
  narrow.replace(narrow.find("position: [0.5, 0.0]"), 20, "position: [{uniform: [0.1, 0.9]}, 0.0]");
  narrow.replace(narrow.find("fovy_deg: 58"), 12, "fovy_deg: 20");
  EXPECT_TRUE(hasErrorWith(errorsOf(narrow), "19:5", {"outside the view of camera 'side'", "projects to pixel"}));
}

TEST_F(ScenarioFileTest, PerceptionSectionFusesCameras) {
  EXPECT_FALSE(parseScenario(kValid, file()).perception.fuse_cameras);
  EXPECT_TRUE(parseScenario(std::string(kValid) + "perception: {fuse_cameras: true}\n", file()).perception.fuse_cameras);
  EXPECT_TRUE(hasErrorWith(errorsOf(std::string(kValid) + "perception: {fuse: true}\n"), "18:14",
                           {"unknown key 'perception.fuse'", "fuse_cameras"}));
  EXPECT_TRUE(hasErrorWith(errorsOf(std::string(kValid) + "perception: {fuse_cameras: maybe}\n"), "18:28",
                           {"'perception.fuse_cameras'"}));
}

TEST_F(ScenarioFileTest, TargetNamingNoObject) {
  const auto errors = errorsOf(edited("target: can", "target: cup"));
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_TRUE(hasError(errors, "17:11", "'task.target' names no object: 'cup'; objects are: can"));
}

// A clutter of hundreds is listed by its first 20 names, not echoed whole (issue 16).
TEST_F(ScenarioFileTest, TargetNamingNoObjectAmongManyListsTheFirstOnes) {
  std::string clutter;
  for (int i = 0; i < 30; ++i) {
    clutter += "  - {name: o" + std::to_string(i) +
               ", shape: cylinder, radius: 0.03, height: 0.1, mass: 0.3, position: [0.5, 0.0]}\n";
  }
  std::string text = edited("objects:\n", "objects:\n" + clutter);
  text.replace(text.find("target: can"), 11, "target: cup");
  const auto errors = errorsOf(text);
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_TRUE(hasErrorWith(errors, "47:11", {"'task.target' names no object", "o18, o19, ... (11 more)"}));
  EXPECT_EQ(errors[0].find("o20"), std::string::npos);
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
    EXPECT_EQ(e.errors()[1], file() + ":13:11: error: 'objects[0].mass' must be in [0.001, 100], got -0.3");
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
table: {size: [1.0, 1.0], center: [0.5, 0.0], height: 0.2}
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
    EXPECT_NE(a.objects[0].friction, b.objects[0].friction) << other;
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

// ---- task ----------------------------------------------------------------------------------

// kValid's task section ends the text, so lines appended to kValid (from line 18) are keys of
// the task map.
std::string withTask(const std::string& lines) { return std::string(kValid) + lines; }

TEST_F(ScenarioFileTest, TaskDefaults) {
  const Scenario s = parseScenario(kValid, file());
  const TaskSpec& t = s.task;
  EXPECT_EQ(t.type, TaskType::kPick);
  EXPECT_EQ(t.target, "can");
  EXPECT_EQ(t.approach_min, 0.10);
  EXPECT_EQ(t.approach_max, 0.15);
  EXPECT_EQ(t.lift, 0.15);
  EXPECT_EQ(t.hold, 2.0);
  EXPECT_EQ(t.retreat, 0.10);
  EXPECT_EQ(t.retries, 2);
  EXPECT_EQ(t.planning_timeout_s, 10.0);
  EXPECT_FALSE(t.place.has_value());
  EXPECT_TRUE(t.stages.empty());
  EXPECT_EQ(t.loc.str(), file() + ":16:3");
  EXPECT_STREQ(taskTypeName(TaskType::kPick), "pick");
  EXPECT_STREQ(taskTypeName(TaskType::kPickPlace), "pick_place");
  EXPECT_STREQ(taskTypeName(TaskType::kCustom), "custom");
}

TEST_F(ScenarioFileTest, TaskKeysParse) {
  const Scenario s = parseScenario(withTask("  approach: {min: 0.05, max: 0.2}\n"
                                            "  lift: 0.2\n"
                                            "  hold: 0\n"
                                            "  retreat: 0.07\n"
                                            "  retries: 0\n"
                                            "  planning_timeout_s: 2.5\n"),
                                   file());
  const TaskSpec& t = s.task;
  EXPECT_EQ(t.approach_min, 0.05);
  EXPECT_EQ(t.approach_max, 0.2);
  EXPECT_EQ(t.lift, 0.2);
  EXPECT_EQ(t.hold, 0.0);
  EXPECT_EQ(t.retreat, 0.07);
  EXPECT_EQ(t.retries, 0);
  EXPECT_EQ(t.planning_timeout_s, 2.5);
  // A plain number means min = max.
  const Scenario plain = parseScenario(withTask("  approach: 0.12\n  retries: 5\n"), file());
  EXPECT_EQ(plain.task.approach_min, 0.12);
  EXPECT_EQ(plain.task.approach_max, 0.12);
  EXPECT_EQ(plain.task.retries, 5);
}

TEST_F(ScenarioFileTest, PickPlaceParsesThePlace) {
  const std::string text = edited("type: pick", "type: pick_place") +
                           "  retreat: 0.12\n"
                           "  place:\n"
                           "    region: {x: [0.30, 0.50], y: [-0.35, -0.15]}\n"
                           "    yaw_deg: {uniform: [0, 360]}\n"
                           "    tolerance: 0.01\n"
                           "    max_tilt_deg: 5\n";
  const Scenario s = parseScenario(text, file());
  EXPECT_EQ(s.task.type, TaskType::kPickPlace);
  EXPECT_EQ(s.task.retreat, 0.12);
  ASSERT_TRUE(s.task.place.has_value());
  const PlaceSpec& place = *s.task.place;
  EXPECT_EQ(place.region_x, (std::array<double, 2>{0.30, 0.50}));
  EXPECT_EQ(place.region_y, (std::array<double, 2>{-0.35, -0.15}));
  expectUniform(place.yaw_deg, 0, 360);
  EXPECT_EQ(place.tolerance, 0.01);
  EXPECT_EQ(place.max_tilt_deg, 5.0);
  EXPECT_EQ(place.loc.str(), file() + ":20:5");
  // Defaults of the optional keys.
  const Scenario d = parseScenario(edited("type: pick", "type: pick_place") +
                                       "  place: {region: {x: [0.3, 0.5], y: [-0.3, -0.1]}}\n",
                                   file());
  ASSERT_TRUE(d.task.place.has_value());
  expectFixed(d.task.place->yaw_deg, 0.0);
  EXPECT_EQ(d.task.place->tolerance, 0.02);
  EXPECT_EQ(d.task.place->max_tilt_deg, 10.0);
  EXPECT_EQ(d.task.retreat, 0.10);
}

TEST_F(ScenarioFileTest, TaskErrorsNameTheKey) {
  EXPECT_TRUE(hasError(errorsOf(withTask("  approach: {min: 0.2, max: 0.1}\n")), "18:13",
                       "'task.approach' must have min <= max, got min 0.2 and max 0.1"));
  EXPECT_TRUE(hasError(errorsOf(withTask("  approach: -1\n")), "18:13",
                       "'task.approach' must be > 0, got -1"));
  EXPECT_TRUE(hasError(errorsOf(withTask("  approach: {min: 0.1}\n")), "18:13",
                       "missing required key 'task.approach.max'"));
  EXPECT_TRUE(hasError(errorsOf(withTask("  approach: {min: 0, max: 0.1}\n")), "18:19",
                       "'task.approach.min' must be > 0, got 0"));
  EXPECT_TRUE(hasError(errorsOf(withTask("  approach: [0.1, 0.2]\n")), "18:13",
                       "'task.approach' must be a number or {min, max}, got a sequence"));
  EXPECT_TRUE(hasErrorWith(errorsOf(withTask("  approach: {min: 0.1, max: 0.2, mid: 1}\n")),
                           "18:34", {"unknown key 'task.approach.mid'", "min, max"}));
  EXPECT_TRUE(hasError(errorsOf(withTask("  retries: 2.5\n")), "18:12",
                       "'task.retries' must be an integer, got the scalar '2.5'"));
  EXPECT_TRUE(hasError(errorsOf(withTask("  retries: -1\n")), "18:12",
                       "'task.retries' must be in [0, 1000], got -1"));
  EXPECT_TRUE(hasError(errorsOf(withTask("  planning_timeout_s: 0\n")), "18:23",
                       "'task.planning_timeout_s' must be > 0, got 0"));
  EXPECT_TRUE(hasError(errorsOf(withTask("  lift: 0\n")), "18:9", "'task.lift' must be > 0, got 0"));
  EXPECT_TRUE(hasError(errorsOf(withTask("  hold: -1\n")), "18:9",
                       "'task.hold' must be >= 0, got -1"));
  EXPECT_TRUE(hasError(errorsOf(withTask("  retreat: 0\n")), "18:12",
                       "'task.retreat' must be > 0, got 0"));
  EXPECT_TRUE(hasErrorWith(errorsOf(withTask("  aproach: 0.1\n")), "18:3",
                           {"unknown key 'task.aproach'; expected one of: type, target, approach, "
                            "lift, hold, retreat, retries, planning_timeout_s"}));
}

TEST_F(ScenarioFileTest, PlaceAndStagesBelongToTheirTaskTypes) {
  EXPECT_TRUE(hasError(errorsOf(edited("type: pick", "type: pick_place")), "16:3",
                       "missing required key 'task.place'"));
  EXPECT_TRUE(hasError(
      errorsOf(withTask("  place: {region: {x: [0.3, 0.5], y: [-0.3, -0.1]}}\n")), "18:3",
      "'task.place' is not valid for type pick (use type pick_place to place)"));
  EXPECT_TRUE(hasError(errorsOf(withTask("  stages: [{type: current_state}]\n")), "18:3",
                       "'task.stages' is only valid for type custom (this task is pick)"));
  EXPECT_TRUE(hasError(errorsOf(edited("type: pick", "type: pick_place") +
                                "  place: {region: {x: [0.3, 0.5], y: [-0.3, -0.1]}}\n"
                                "  stages: [{type: current_state}]\n"),
                       "19:3",
                       "'task.stages' is only valid for type custom (this task is pick_place)"));
  EXPECT_TRUE(hasError(errorsOf(edited("type: pick", "type: custom")), "16:3",
                       "missing required key 'task.stages'"));
  // A custom task may have a place (generate_place_pose uses it).
  const Scenario s = parseScenario(edited("type: pick", "type: custom") +
                                       "  place: {region: {x: [0.3, 0.5], y: [-0.3, -0.1]}}\n"
                                       "  stages: [{type: current_state}]\n",
                                   file());
  EXPECT_EQ(s.task.type, TaskType::kCustom);
  EXPECT_TRUE(s.task.place.has_value());
}

TEST_F(ScenarioFileTest, PlaceErrors) {
  const std::string pp = edited("type: pick", "type: pick_place");
  // Line 18 is "  place:", 19 the first key in it.
  EXPECT_TRUE(hasError(errorsOf(pp + "  place:\n    region: {x: [0.5, 0.3], y: [-0.3, -0.1]}\n"),
                       "19:17", "'task.place.region.x' must be [lo, hi] with lo < hi, got [0.5, 0.3]"));
  EXPECT_TRUE(hasError(errorsOf(pp + "  place:\n    region: {x: [0.3, 0.5]}\n"), "19:13",
                       "missing required key 'task.place.region.y'"));
  EXPECT_TRUE(hasError(errorsOf(pp + "  place:\n    tolerance: 0.01\n"), "19:5",
                       "missing required key 'task.place.region'"));
  // The table's top is x in [0, 1], y in [-0.5, 0.5].
  EXPECT_TRUE(hasErrorWith(errorsOf(pp + "  place:\n    region: {x: [0.3, 1.5], y: [-0.3, -0.1]}\n"),
                           "19:13", {"'task.place.region' is not on the table top"}));
  const std::string region = pp + "  place:\n    region: {x: [0.3, 0.5], y: [-0.3, -0.1]}\n";
  EXPECT_TRUE(hasError(errorsOf(region + "    tolerence: 0.1\n"), "20:5",
                       "unknown key 'task.place.tolerence'; expected one of: region, yaw_deg, "
                       "tolerance, max_tilt_deg"));
  EXPECT_TRUE(hasError(errorsOf(region + "    tolerance: 0\n"), "20:16",
                       "'task.place.tolerance' must be > 0, got 0"));
  EXPECT_TRUE(hasError(errorsOf(region + "    max_tilt_deg: 95\n"), "20:19",
                       "'task.place.max_tilt_deg' must be in (0, 90], got 95"));
  EXPECT_TRUE(hasErrorWith(errorsOf(region + "    yaw_deg: {uniform: [360, 0]}\n"), "20:14",
                           {"'task.place.yaw_deg.uniform'", "lo <= hi"}));
  EXPECT_TRUE(hasError(errorsOf(pp + "  place: [0.3, 0.5]\n"), "18:10",
                       "'task.place' must be a map, got a sequence"));
}

// A custom task whose stages start at line 19 ("  stages:" is line 18).
std::string customWith(const std::string& stage_lines) {
  std::string text = kValid;
  text.replace(text.find("type: pick"), 10, "type: custom");
  return text + "  stages:\n" + stage_lines;
}

// success.min_lift that no episode can reach is refused before anything runs (issue 31): the
// lift that falls short was a `slipped` without a slip, retried until the budget ran out.
TEST_F(ScenarioFileTest, ASuccessLiftNoEpisodeCanReachIsAnErrorNamingTheKeysThatDisagree) {
  EXPECT_TRUE(hasErrorWith(errorsOf(std::string(kValid) + "success:\n  min_lift: 0.5\n"), "19:13",
                           {"'success.min_lift' (0.5 m) is more than 'task.lift' (0.15 m, the default)",
                            "no episode can lift the target that far"}));
  EXPECT_TRUE(hasErrorWith(errorsOf(edited("  target: can\n", "  target: can\n  lift: 0.05\n")), "18:9",
                           {"'success.min_lift' (0.1 m, the default) is more than 'task.lift' (0.05 m)"}));
  EXPECT_TRUE(errorsOf(edited("  target: can\n", "  target: can\n  lift: 0.1\n")).empty()) << "equal is reachable";
  // Within 5 mm of the lift: reachable by the plan, but the arm's sag under load decides. A warning.
  const std::vector<std::string> near =
      parseScenario(edited("  target: can\n", "  target: can\n  lift: 0.102\n"), file()).warnings;
  ASSERT_EQ(near.size(), 1u);
  EXPECT_NE(near[0].find(":18:9: warning: 'success.min_lift' (0.1 m, the default) is within 5 mm of 'task.lift' "
                         "(0.102 m)"),
            std::string::npos)
      << near[0];
  EXPECT_NE(near[0].find("may still end not_lifted"), std::string::npos) << near[0];
  EXPECT_TRUE(parseScenario(edited("  target: can\n", "  target: can\n  lift: 0.106\n"), file()).warnings.empty());

  const std::string attached_then_up =
      "    - type: current_state\n"                                                                   // 19
      "    - {type: modify_planning_scene, attach: target}\n"                                         // 20
      "    - {type: move_relative, direction: [0, 0, 1], min_distance: 0.01, max_distance: 0.05}\n"   // 21
      "    - {type: move_relative, direction: [1, 0, 1], min_distance: 0.01, max_distance: 0.02}\n";  // 22
  EXPECT_TRUE(hasErrorWith(errorsOf(customWith(attached_then_up) + "success:\n  min_lift: 0.1\n"), "24:13",
                           {"'success.min_lift' (0.1 m) is more than the custom task's stages can raise the target "
                            "once it is attached",
                            "('task.stages[2]', 'task.stages[3]', at their max_distance)"}));
  EXPECT_TRUE(errorsOf(customWith(attached_then_up) + "success:\n  min_lift: 0.06\n").empty())
      << "0.05 m straight up and 0.014 m of a diagonal reach 0.064 m";
  const std::vector<std::string> close_to_reach =
      parseScenario(customWith(attached_then_up) + "success:\n  min_lift: 0.06\n", file()).warnings;
  ASSERT_EQ(close_to_reach.size(), 1u) << "within 5 mm of the 0.064 m the stages reach";
  EXPECT_NE(close_to_reach[0].find(":24:13: warning: 'success.min_lift' (0.06 m) is within 5 mm of what the custom "
                                   "task's stages can raise the target once it is attached (0.0641421 m)"),
            std::string::npos)
      << close_to_reach[0];
  EXPECT_TRUE(parseScenario(customWith(attached_then_up) + "success:\n  min_lift: 0.05\n", file()).warnings.empty());
  // A stage after the attach that may go anywhere (a connect) leaves the reach unknown: no error.
  EXPECT_TRUE(errorsOf(customWith(attached_then_up + "    - {type: connect}\n    - {type: fixed_state, named: home}\n") +
                       "success:\n  min_lift: 0.5\n")
                  .empty());
}

constexpr const char* kTree =
    "    - type: current_state\n"                                               // 19
    "    - {type: fixed_state, name: start, named: home}\n"                     // 20
    "    - {type: gripper, width: open}\n"                                      // 21
    "    - {type: gripper, name: shut, width: close}\n"                        // 22
    "    - type: connect\n"                                                     // 23
    "      planner: RRTstar\n"                                                  // 24
    "      time_budget_s: 2\n"                                                  // 25
    "      timeout_s: 30\n"                                                     // 26
    "      max_solutions: 3\n"                                                  // 27
    "    - type: serial\n"                                                      // 28
    "      name: grasp\n"                                                       // 29
    "      children:\n"                                                         // 30
    "        - {type: move_relative, name: approach, direction: [0, 0, 1], frame: tcp,\n"  // 31
    "           min_distance: 0.1, max_distance: 0.15}\n"                       // 32
    "        - type: compute_ik\n"                                              // 33
    "          max_ik_solutions: 4\n"                                           // 34
    "          children:\n"                                                     // 35
    "            - {type: generate_grasps, max_candidates: 10, min_score: 0.5}\n"  // 36
    "        - {type: modify_planning_scene, allow: [fingers, target]}\n"       // 37
    "        - {type: modify_planning_scene, attach: target}\n"                 // 38
    "    - type: alternatives\n"                                                // 39
    "      children:\n"                                                         // 40
    "        - {type: move_to, named: home}\n"                                  // 41
    "        - {type: move_to, position: [0.4, 0, 0.3]}\n"                      // 42
    "        - {type: move_to, joints: [0, -1, 1, 0, 0, 0]}\n"                  // 43
    "    - type: fallbacks\n"                                                   // 44
    "      children:\n"                                                         // 45
    "        - {type: fixed_state, joints: [0, 0, 0, 0, 0, 0.5]}\n"             // 46
    "        - {type: modify_planning_scene, detach: target}\n"                 // 47
    "        - {type: modify_planning_scene, forbid: [robot, table]}\n";        // 48

// An alias bomb: each level a serial of ten aliases of the one before, 10^9 stages in 12 lines
// (6 GB, then a hang or exit 3 before, issue 16). Refused after 1000 stages, at once.
TEST_F(ScenarioFileTest, AStageAliasBombIsRefused) {
  std::string stages = "    - &s0 {type: current_state}\n";
  for (int level = 1; level <= 9; ++level) {
    const std::string prev = "*s" + std::to_string(level - 1);
    stages += "    - &s" + std::to_string(level) + " {type: serial, children: [" + prev;
    for (int i = 1; i < 10; ++i) stages += ", " + prev;
    stages += "]}\n";
  }
  const auto start = std::chrono::steady_clock::now();
  const auto errors = errorsOf(customWith(stages));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  EXPECT_NE(joined(errors).find("the task has more than 1000 stages (a YAML alias repeated?)"), std::string::npos)
      << joined(errors);
  // Nesting deeper than 32 levels.
  std::string deep = "    - ";
  for (int i = 0; i < 40; ++i) deep += "{type: serial, children: [";
  deep += "{type: current_state}";
  for (int i = 0; i < 40; ++i) deep += "]}";
  EXPECT_NE(joined(errorsOf(customWith(deep + "\n"))).find("stages nested deeper than 32 levels"), std::string::npos);
}

TEST_F(ScenarioFileTest, CustomStageTreeParsesWithNestingAndProperties) {
  const Scenario s = parseScenario(customWith(kTree), file());
  const std::vector<StageSpec>& st = s.task.stages;
  ASSERT_EQ(st.size(), 8u);
  EXPECT_EQ(st[0].type, StageType::kCurrentState);
  EXPECT_EQ(st[0].name, "current_state");  // the type when no name is given
  EXPECT_TRUE(st[0].properties.empty());
  EXPECT_EQ(st[0].loc.str(), file() + ":19:7");

  EXPECT_EQ(st[1].name, "start");
  EXPECT_EQ(st[1].text("named"), "home");
  EXPECT_FALSE(st[1].has("name"));  // name, type and children are not properties
  EXPECT_FALSE(st[1].has("type"));

  EXPECT_EQ(st[2].text("width"), "open");
  EXPECT_FALSE(st[2].number("width").has_value());  // of another alternative: absent
  EXPECT_EQ(st[3].text("width", "none"), "close");

  const StageSpec& connect = st[4];
  EXPECT_EQ(connect.text("planner", "RRTConnect"), "RRTstar");
  EXPECT_EQ(connect.number("time_budget_s", 1.0), 2.0);
  EXPECT_EQ(connect.number("timeout_s", 1.0), 30.0);
  EXPECT_EQ(connect.number("max_solutions", 1.0), 3.0);
  EXPECT_EQ(connect.number("absent", 7.0), 7.0);
  ASSERT_NE(connect.find("planner"), nullptr);
  EXPECT_EQ(connect.find("planner")->loc.str(), file() + ":24:16");
  EXPECT_EQ(connect.find("absent"), nullptr);

  const StageSpec& grasp = st[5];
  EXPECT_EQ(grasp.type, StageType::kSerial);
  EXPECT_EQ(grasp.name, "grasp");
  ASSERT_EQ(grasp.children.size(), 4u);
  const StageSpec& approach = grasp.children[0];
  EXPECT_EQ(approach.name, "approach");
  EXPECT_EQ(approach.vec("direction"), (std::vector<double>{0, 0, 1}));
  EXPECT_EQ(approach.text("frame", "world"), "tcp");
  EXPECT_EQ(approach.number("min_distance"), 0.1);
  EXPECT_EQ(approach.number("max_distance"), 0.15);
  EXPECT_EQ(approach.loc.str(), file() + ":31:11");
  const StageSpec& ik = grasp.children[1];
  EXPECT_EQ(ik.type, StageType::kComputeIk);
  EXPECT_EQ(ik.number("max_ik_solutions", 8), 4.0);
  ASSERT_EQ(ik.children.size(), 1u);
  EXPECT_EQ(ik.children[0].type, StageType::kGenerateGrasps);
  EXPECT_EQ(ik.children[0].number("max_candidates"), 10.0);
  EXPECT_EQ(ik.children[0].number("min_score"), 0.5);
  EXPECT_EQ(ik.children[0].loc.str(), file() + ":36:15");
  EXPECT_EQ(grasp.children[2].texts("allow"), (std::vector<std::string>{"fingers", "target"}));
  EXPECT_EQ(grasp.children[3].text("attach"), "target");
  EXPECT_TRUE(grasp.children[3].texts("attach").empty());

  const StageSpec& alternatives = st[6];
  EXPECT_EQ(alternatives.type, StageType::kAlternatives);
  ASSERT_EQ(alternatives.children.size(), 3u);
  EXPECT_EQ(alternatives.children[0].text("named"), "home");
  EXPECT_EQ(alternatives.children[1].vec("position"), (std::vector<double>{0.4, 0, 0.3}));
  EXPECT_EQ(alternatives.children[2].vec("joints"), (std::vector<double>{0, -1, 1, 0, 0, 0}));
  EXPECT_TRUE(alternatives.children[2].vec("position").empty());

  const StageSpec& fallbacks = st[7];
  EXPECT_EQ(fallbacks.type, StageType::kFallbacks);
  ASSERT_EQ(fallbacks.children.size(), 3u);
  EXPECT_EQ(fallbacks.children[0].vec("joints"), (std::vector<double>{0, 0, 0, 0, 0, 0.5}));
  EXPECT_EQ(fallbacks.children[1].text("detach"), "target");
  EXPECT_EQ(fallbacks.children[2].texts("forbid"), (std::vector<std::string>{"robot", "table"}));
}

// Garbage in every value of a custom tree (and of a counted object): only ScenarioError may
// come out.
TEST_F(ScenarioFileTest, GarbageInAStageTreeNeverEscapesAsAnotherException) {
  const std::vector<std::string> junk = {"", "~", "[]", "{}", "[1, [2]]", "{a: 1}", "\"x\"",
                                         "-1e999", ".nan", "2.5", "true", "[target, target]"};
  const std::string text = customWith(kTree) + "    - {type: compute_ik, children: " +
                           "[{type: generate_place_pose}]}\n";
  std::string with_count = text;
  with_count.replace(with_count.find("    mass: 0.3\n"), 14, "    mass: 0.3\n    count: [1, 2]\n");
  for (const std::string& base : {text, with_count}) {
    std::istringstream lines(base);
    std::vector<std::string> all;
    for (std::string l; std::getline(lines, l);) all.push_back(l);
    for (size_t i = 0; i < all.size(); ++i) {
      // Replace the value after each ": " of the line in turn.
      for (size_t colon = all[i].find(": "); colon != std::string::npos;
           colon = all[i].find(": ", colon + 1)) {
        for (const std::string& j : junk) {
          std::string text_i;
          for (size_t k = 0; k < all.size(); ++k) {
            text_i += (k == i ? all[k].substr(0, colon + 2) + j : all[k]) + "\n";
          }
          try {
            parseScenario(text_i, file());
          } catch (const ScenarioError&) {
          } catch (const std::exception& e) {
            ADD_FAILURE() << "line " << i + 1 << " = '" << j << "': " << e.what();
          }
        }
      }
    }
  }
}

TEST_F(ScenarioFileTest, UnknownStageTypeNamesItsPathAndListsTheTypes) {
  const auto errors = errorsOf(customWith("    - type: current_state\n"
                                          "    - type: serial\n"
                                          "      children:\n"
                                          "        - type: computeik\n"));
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_TRUE(hasError(errors, "22:17",
                       "unknown stage type 'computeik' in 'task.stages[1].children[0].type'; "
                       "expected one of: serial, alternatives, fallbacks, current_state, "
                       "fixed_state, gripper, connect, move_to, move_relative, compute_ik, "
                       "generate_grasps, generate_place_pose, modify_planning_scene, or a plugin's type "
                       "(loaded with --plugin FILE.so)"));
}

TEST_F(ScenarioFileTest, StagePropertyErrors) {
  const auto one = [&](const std::string& stage) { return errorsOf(customWith(stage)); };
  // Line 19 is the stage; in "    - {type: gripper, width: 0.2}" the map starts at column 7.
  // A width cannot be commanded: the gripper closes with a force (the builder has no width).
  EXPECT_TRUE(hasError(one("    - {type: gripper, width: 0.04}\n"), "19:30",
                       "'task.stages[0].width' must be one of: open, close; got '0.04' (the gripper is "
                       "force-controlled: close grips with gripper.grip_force)"));
  EXPECT_TRUE(hasErrorWith(one("    - {type: gripper, width: wide}\n"), "19:30",
                           {"'task.stages[0].width' must be one of: open, close; got 'wide'"}));
  EXPECT_TRUE(hasError(one("    - {type: gripper}\n"), "19:7",
                       "missing required key 'task.stages[0].width' of gripper stage 'gripper'"));
  EXPECT_TRUE(hasError(one("    - {type: connect, name: plan, planer: PRM}\n"), "19:35",
                       "unknown key 'task.stages[0].planer' of connect stage 'plan'; expected one "
                       "of: type, name, max_solutions, timeout_s, planner, time_budget_s"));
  EXPECT_TRUE(hasError(one("    - {type: connect, planner: RRT}\n"), "19:32",
                       "'task.stages[0].planner' must be one of: RRTConnect, RRTstar, PRM, "
                       "BiTRRT, KPIECE1; got 'RRT'"));
  EXPECT_TRUE(hasError(one("    - {type: connect, time_budget_s: 0}\n"), "19:38",
                       "'task.stages[0].time_budget_s' must be > 0, got 0"));
  EXPECT_TRUE(hasError(one("    - {type: current_state, max_solutions: 2.5}\n"), "19:44",
                       "'task.stages[0].max_solutions' must be an integer, got the scalar '2.5'"));
  EXPECT_TRUE(hasError(one("    - {type: current_state, max_solutions: 0}\n"), "19:44",
                       "'task.stages[0].max_solutions' must be >= 1, got 0"));
  EXPECT_TRUE(hasError(one("    - {type: current_state, timeout_s: -1}\n"), "19:40",
                       "'task.stages[0].timeout_s' must be > 0, got -1"));
  EXPECT_TRUE(hasError(one("    - {type: current_state, name: [a]}\n"), "19:35",
                       "'task.stages[0].name' must be a non-empty string, got a sequence"));
  EXPECT_TRUE(hasError(one("    - {type: current_state, children: [{type: current_state}]}\n"),
                       "19:29",
                       "'task.stages[0].children' is not allowed: a current_state stage has no "
                       "children (only serial, alternatives, fallbacks, compute_ik have)"));
  EXPECT_TRUE(hasError(one("    - {name: x}\n"), "19:7", "missing required key 'task.stages[0].type'"));
  EXPECT_TRUE(hasError(one("    - current_state\n"), "19:7",
                       "'task.stages[0]' must be a map, got the scalar 'current_state'"));
  EXPECT_TRUE(hasError(errorsOf(customWith("").substr(0, customWith("").size() - 1) +
                                " {type: serial}\n"),
                       "18:11", "'task.stages' must be a non-empty list of stages, got a map"));
  EXPECT_TRUE(hasError(errorsOf(customWith("").substr(0, customWith("").size() - 1) + " []\n"),
                       "18:11", "'task.stages' must be a non-empty list of stages, got an empty list"));
}

TEST_F(ScenarioFileTest, StageGeometryErrors) {
  const auto one = [&](const std::string& stage) { return errorsOf(customWith(stage)); };
  const std::string lift = "    - {type: move_relative, name: lift, direction: [0, 0, 1], ";
  EXPECT_TRUE(hasError(one(lift + "min_distance: 0.1}\n"), "19:7",
                       "missing required key 'task.stages[0].max_distance' of move_relative "
                       "stage 'lift'"));
  EXPECT_TRUE(hasError(one(lift + "min_distance: 0.1, max_distance: 0.05}\n"), "19:96",
                       "'task.stages[0].max_distance' must be >= min_distance, got 0.05 < 0.1"));
  EXPECT_TRUE(hasError(one(lift + "min_distance: 0, max_distance: 0.05}\n"), "19:77",
                       "'task.stages[0].min_distance' must be > 0, got 0"));
  EXPECT_TRUE(hasError(one(lift + "min_distance: 0.1, max_distance: 0.2, frame: base}\n"), "19:108",
                       "'task.stages[0].frame' must be one of: world, tcp; got 'base'"));
  const std::string distances = "min_distance: 0.1, max_distance: 0.2}\n";
  EXPECT_TRUE(hasError(one("    - {type: move_relative, direction: [0, 0, 0], " + distances),
                       "19:40", "'task.stages[0].direction' must not be all zero"));
  EXPECT_TRUE(hasError(one("    - {type: move_relative, direction: [0, 1], " + distances), "19:40",
                       "'task.stages[0].direction' must be a list of 3 numbers, got 2 elements"));
  EXPECT_TRUE(hasError(one("    - {type: move_relative, direction: [0, up, 1], " + distances),
                       "19:44", "'task.stages[0].direction[1]' must be a plain number, got the "
                       "scalar 'up'"));
  EXPECT_TRUE(hasError(one("    - {type: move_relative, " + distances), "19:7",
                       "missing required key 'task.stages[0].direction' of move_relative stage "
                       "'move_relative'"));
  EXPECT_TRUE(hasError(one("    - {type: fixed_state, joints: [0, 0, 0, 0, 0]}\n"), "19:35",
                       "'task.stages[0].joints' must be a list of 6 numbers (one per arm joint), got 5 elements"));
  EXPECT_TRUE(hasError(one("    - {type: fixed_state}\n"), "19:7",
                       "'task.stages[0]' (fixed_state stage 'fixed_state') must give exactly one "
                       "of: joints, named; got none"));
  EXPECT_TRUE(hasError(one("    - {type: fixed_state, named: home, joints: [0, 0, 0, 0, 0, 0]}\n"),
                       "19:7",
                       "'task.stages[0]' (fixed_state stage 'fixed_state') must give exactly one "
                       "of: joints, named; got joints, named"));
  EXPECT_TRUE(hasError(one("    - {type: fixed_state, named: away}\n"), "19:34",
                       "'task.stages[0].named' must be one of: home; got 'away'"));
  EXPECT_TRUE(hasError(one("    - {type: move_to, name: up, position: [0, 0, 1], named: home}\n"),
                       "19:7",
                       "'task.stages[0]' (move_to stage 'up') must give exactly one of: joints, "
                       "named, position; got named, position"));
  EXPECT_TRUE(hasError(one("    - {type: generate_grasps, min_score: 1.5}\n"), "19:42",
                       "'task.stages[0].min_score' must be in [0, 1], got 1.5"));
  EXPECT_TRUE(hasError(one("    - {type: generate_grasps, max_candidates: 0}\n"), "19:47",
                       "'task.stages[0].max_candidates' must be >= 1, got 0"));
}

TEST_F(ScenarioFileTest, StageChildrenErrors) {
  const auto one = [&](const std::string& stage) { return errorsOf(customWith(stage)); };
  EXPECT_TRUE(hasError(one("    - {type: serial, name: grasp}\n"), "19:7",
                       "missing required key 'task.stages[0].children' of serial stage 'grasp'"));
  EXPECT_TRUE(hasError(one("    - {type: alternatives, children: []}\n"), "19:38",
                       "'task.stages[0].children' must be a non-empty list of stages, got an "
                       "empty list"));
  EXPECT_TRUE(hasError(one("    - type: compute_ik\n"
                           "      children:\n"
                           "        - {type: generate_grasps}\n"
                           "        - {type: generate_grasps}\n"),
                       "21:9",
                       "'task.stages[0].children' of compute_ik stage 'compute_ik' must hold "
                       "exactly 1 stage, got 2"));
  EXPECT_TRUE(hasError(one("    - type: compute_ik\n"
                           "      children:\n"
                           "        - {type: connect}\n"),
                       "21:18",
                       "'task.stages[0].children[0].type' is connect; the child of a compute_ik "
                       "stage must be one of: generate_grasps, generate_place_pose"));
  EXPECT_TRUE(hasError(one("    - type: compute_ik\n"
                           "      children:\n"
                           "        - {type: generate_place_pose}\n"),
                       "21:11",
                       "'task.stages[0].children[0]': a generate_place_pose stage needs "
                       "'task.place', which is not given"));
  // With a place, generate_place_pose is fine.
  std::string with_place = customWith("    - type: compute_ik\n"
                                      "      children:\n"
                                      "        - {type: generate_place_pose}\n");
  with_place.replace(with_place.find("  stages:"), 9,
                     "  place: {region: {x: [0.3, 0.5], y: [-0.3, -0.1]}}\n  stages:");
  EXPECT_TRUE(errorsOf(with_place).empty()) << joined(errorsOf(with_place));
}

TEST_F(ScenarioFileTest, PlanningSceneEntityErrors) {
  const auto one = [&](const std::string& stage) { return errorsOf(customWith(stage)); };
  EXPECT_TRUE(hasError(one("    - {type: modify_planning_scene, attach: table}\n"), "19:45",
                       "'task.stages[0].attach' must be one of: target; got 'table' (the planner knows "
                       "the objects only as perception found them)"));
  // An object's name is no entity, even the target's: the planner names detections.
  EXPECT_TRUE(hasError(one("    - {type: modify_planning_scene, allow: [fingers, can]}\n"),
                       "19:54",
                       "'task.stages[0].allow[1]' names no entity: 'can'; expected one of: "
                       "target, table, fingers, gripper, robot (the planner knows the objects only as "
                       "perception found them)"));
  EXPECT_TRUE(hasError(one("    - {type: modify_planning_scene, allow: [fingers]}\n"), "19:44",
                       "'task.stages[0].allow' must be a list of 2 entities, got 1 elements"));
  EXPECT_TRUE(hasError(one("    - {type: modify_planning_scene, forbid: [robot, robot]}\n"),
                       "19:45",
                       "'task.stages[0].forbid' must name two different entities, got 'robot' "
                       "twice"));
  EXPECT_TRUE(hasError(one("    - {type: modify_planning_scene, attach: target, detach: target}\n"),
                       "19:7",
                       "'task.stages[0]' (modify_planning_scene stage 'modify_planning_scene') "
                       "must give exactly one of: attach, detach, allow, forbid; got attach, "
                       "detach"));
  EXPECT_TRUE(hasError(one("    - {type: modify_planning_scene}\n"), "19:7",
                       "'task.stages[0]' (modify_planning_scene stage 'modify_planning_scene') "
                       "must give exactly one of: attach, detach, allow, forbid; got none"));
}

TEST_F(ScenarioFileTest, AllStageErrorsAreCollectedInFileOrder) {
  const std::string text = customWith("    - {type: gripper, width: 1}\n"             // 19
                                      "    - type: serial\n"                           // 20
                                      "      children:\n"                              // 21
                                      "        - {type: connect, planner: RRT}\n"      // 22
                                      "        - {type: move_to}\n"                    // 23
                                      "    - {type: teleport}\n");                     // 24
  const std::string with_task_error =
      text.substr(0, text.find("  stages:")) + "  retries: 1.5\n" + text.substr(text.find("  stages:"));
  try {
    parseScenario(with_task_error, file());
    FAIL() << "no ScenarioError";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.errors().size(), 5u) << e.what();
    const std::vector<std::string> at = {":18:12: error: 'task.retries'",
                                         ":20:30: error: 'task.stages[0].width'",
                                         ":23:36: error: 'task.stages[1].children[0].planner'",
                                         ":24:11: error: 'task.stages[1].children[1]' (move_to",
                                         ":25:14: error: unknown stage type 'teleport'"};
    for (size_t i = 0; i < at.size(); ++i) {
      EXPECT_EQ(e.errors()[i].rfind(file() + at[i], 0), 0u) << e.errors()[i];
    }
  }
}

// ---- objects with a count ------------------------------------------------------------------

TEST_F(ScenarioFileTest, CountParses) {
  const Scenario s = parseScenario(
      edited("task:", "  - {name: box, shape: box, size: [0.05, 0.05, 0.05], mass: 0.2, "
                      "position: [0.2, 0.2], count: [1, 3]}\ntask:"),
      file());
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_FALSE(s.objects[0].count.has_value());
  ASSERT_TRUE(s.objects[1].count.has_value());
  EXPECT_EQ(*s.objects[1].count, (std::array<int, 2>{1, 3}));
}

TEST_F(ScenarioFileTest, CountErrors) {
  // Line 15 is the added object; its count value starts at column 14.
  const auto with = [&](const std::string& count) {
    return errorsOf(edited("task:", "  - name: box\n    count: " + count +
                                        "\n    shape: box\n    size: [0.05, 0.05, 0.05]\n"
                                        "    mass: 0.2\n    position: [0.2, 0.2]\ntask:"));
  };
  EXPECT_TRUE(hasError(with("[3, 2]"), "16:12",
                       "'objects[1].count' must be [lo, hi] with lo <= hi, got [3, 2]"));
  EXPECT_TRUE(hasError(with("[0, 2]"), "16:13", "'objects[1].count[0]' must be in [1, 1000], got 0"));
  EXPECT_TRUE(hasError(with("[1.5, 2]"), "16:13",
                       "'objects[1].count[0]' must be an integer, got the scalar '1.5'"));
  EXPECT_TRUE(hasError(with("2"), "16:12",
                       "'objects[1].count' must be a list of 2 integers, got the scalar '2'"));
  // The target must be a single object.
  EXPECT_TRUE(hasError(errorsOf(edited("    mass: 0.3\n", "    mass: 0.3\n    count: [1, 2]\n")),
                       "18:11",
                       "'task.target' names object 'can', which has a count; the target must be "
                       "a single object"));
  // No other object may take the name of a copy.
  std::string clash = edited("task:", "  - {name: box, shape: box, size: [0.05, 0.05, 0.05], "
                                      "mass: 0.2, position: [0.2, 0.2], count: [1, 3]}\n"
                                      "  - {name: box_3, shape: box, size: [0.05, 0.05, 0.05], "
                                      "mass: 0.2, position: [0.2, -0.2]}\ntask:");
  EXPECT_TRUE(hasError(errorsOf(clash), "16:12",
                       "'objects[2].name' 'box_3' is also the name of a copy of objects[1] ('box' "
                       "with a count)"));
  clash.replace(clash.find("box_3"), 5, "box_4");  // beyond the count: no copy has that name
  EXPECT_TRUE(errorsOf(clash).empty()) << joined(errorsOf(clash));
}

// The sampler's engine is seeded from the scene-sample stream of the one seed scheme
// (common/seeds.h) and draws in the order documented at sample(): the first object's radius,
// height, mass (a normal, redrawn outside 3 sigma), friction, then y and x of its first
// placement (the empty table takes it), then yaw.
TEST_F(SampleTest, DrawsComeFromTheSceneSampleStreamInTheDocumentedOrder) {
  for (uint64_t seed : {0ull, 7ull, 1ull << 40}) {
    std::mt19937_64 rng(deriveSeed(seed, SeedStream::kSceneSample, 0));
    const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const double radius = uniform(0.02, 0.04), height = uniform(0.05, 0.15);
    double mass = 0;
    do {
      mass = std::normal_distribution<double>(0.3, 0.05)(rng);
    } while (mass < 0.15 || mass > 0.45);
    const double friction = uniform(0.8, 1.2), y = uniform(-0.4, 0.4), x = uniform(0.1, 0.9);
    const double yaw = uniform(10, 80);
    const SceneInstance instance = sample(scenario_, seed);  // a reference into a temporary dangled
    const ObjectInstance& a = instance.objects.at(0);
    EXPECT_EQ(a.radius, radius) << seed;
    EXPECT_EQ(a.height, height) << seed;
    EXPECT_EQ(a.mass, mass) << seed;
    EXPECT_EQ(a.friction, friction) << seed;
    EXPECT_EQ(a.X_WO.translation().head<2>(), Eigen::Vector2d(x, y)) << seed;
    EXPECT_NEAR(yawDeg(a.X_WO), yaw, 1e-9) << seed;
  }
}

// The count is the object's first draw, from std::uniform_int_distribution on the engine; a
// placement try then draws y before x.
TEST_F(ScenarioFileTest, CountIsTheFirstDrawOfItsObject) {
  const Scenario s = parseScenario(
      "robot: {model: model.xml, home: [0, 0, 0, 0, 0, 0]}\n"
      "table: {size: [1.0, 1.0], center: [0.5, 0.0]}\n"
      "objects:\n"
      "  - {name: o, count: [1, 5], shape: cylinder, radius: 0.02, height: 0.1, mass: 0.2,\n"
      "     position: [{uniform: [0.1, 0.5]}, {uniform: [-0.4, 0.4]}]}\n"
      "  - {name: t, shape: cylinder, radius: 0.03, height: 0.1, mass: 0.2, position: [0.8, 0]}\n"
      "task: {type: pick, target: t}\n",
      file());
  for (uint64_t seed : {1ull, 2ull, 3ull, 99ull, 1ull << 40}) {
    std::mt19937_64 rng(deriveSeed(seed, SeedStream::kSceneSample, 0));
    const int n = std::uniform_int_distribution<int>(1, 5)(rng);
    const double y = std::uniform_real_distribution<double>(-0.4, 0.4)(rng);
    const double x = std::uniform_real_distribution<double>(0.1, 0.5)(rng);
    const SceneInstance inst = sample(s, seed);
    ASSERT_EQ(inst.objects.size(), static_cast<size_t>(n) + 1) << seed;
    // The first copy's first try (the table is empty).
    EXPECT_EQ(inst.objects[0].X_WO.translation().head<2>(), Eigen::Vector2d(x, y)) << seed;
  }
}

// A fixed count draws nothing: count [3, 3] samples like three plain entries of the same spec.
TEST_F(ScenarioFileTest, FixedCountSamplesLikeRepeatedEntries) {
  const std::string entry =
      "shape: cylinder, radius: {uniform: [0.02, 0.03]}, height: 0.1, mass: 0.2, "
      "position: [{uniform: [0.1, 0.9]}, {uniform: [-0.4, 0.4]}], yaw_deg: {uniform: [0, 90]}}\n";
  const std::string head =
      "robot: {model: model.xml, home: [0, 0, 0, 0, 0, 0]}\n"
      "table: {size: [1.0, 1.0], center: [0.5, 0.0]}\n"
      "objects:\n"
      "  - {name: t, " + entry;
  const std::string tail = "task: {type: pick, target: t}\n";
  const Scenario counted = parseScenario(head + "  - {name: o, count: [3, 3], " + entry + tail, file());
  const Scenario plain = parseScenario(head + "  - {name: o_1, " + entry + "  - {name: o_2, " +
                                           entry + "  - {name: o_3, " + entry + tail,
                                       file());
  for (uint64_t seed = 0; seed < 20; ++seed) {
    const SceneInstance a = sample(counted, seed);
    ASSERT_EQ(a.objects.size(), 4u);
    expectSameInstance(a, sample(plain, seed));
  }
}

// ---- the bundled scenarios -----------------------------------------------------------------

bool haveModel() { return fs::exists("models/ur5e_gripper.xml"); }

TEST(BundledScenarioTest, AllLoadWithoutError) {
  if (!haveModel()) GTEST_SKIP() << "models/ur5e_gripper.xml is not in this tree";
  for (const char* name : {"pick_cylinder", "pick_place_cylinder", "clutter", "custom_pick",
                           "three_cylinders", "three_cylinders_noisy"}) {
    const std::string path = std::string("scenarios/") + name + ".yaml";
    try {
      const Scenario s = loadScenario(path);
      EXPECT_EQ(s.name, name);
      EXPECT_NO_THROW(sample(s, s.seed)) << path;
    } catch (const ScenarioError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

TEST(BundledScenarioTest, PickPlaceCylinder) {
  if (!haveModel()) GTEST_SKIP() << "models/ur5e_gripper.xml is not in this tree";
  const Scenario s = loadScenario("scenarios/pick_place_cylinder.yaml");
  EXPECT_EQ(s.task.type, TaskType::kPickPlace);
  EXPECT_EQ(s.task.target, "can");
  EXPECT_EQ(s.task.retreat, 0.10);
  EXPECT_EQ(s.task.approach_min, 0.10);
  EXPECT_EQ(s.task.approach_max, 0.15);
  ASSERT_TRUE(s.task.place.has_value());
  EXPECT_EQ(s.task.place->region_x, (std::array<double, 2>{0.40, 0.55}));
  EXPECT_EQ(s.task.place->region_y, (std::array<double, 2>{-0.25, -0.10}));
  ASSERT_EQ(s.objects.size(), 1u);
  expectUniform(s.objects[0].xy[0], 0.40, 0.60);
  expectUniform(s.objects[0].xy[1], 0.05, 0.20);
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    const Eigen::Vector3d p = sample(s, seed).objects[0].X_WO.translation();
    EXPECT_GT(p.y(), s.task.place->region_y[1]);  // starts clear of the place region
  }
}

TEST(BundledScenarioTest, ClutterSamplesForTwoHundredSeeds) {
  if (!haveModel()) GTEST_SKIP() << "models/ur5e_gripper.xml is not in this tree";
  const Scenario s = loadScenario("scenarios/clutter.yaml");
  EXPECT_EQ(s.task.type, TaskType::kPick);
  EXPECT_EQ(s.task.target, "can");
  std::set<size_t> obstacle_counts;
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    SceneInstance inst;
    ASSERT_NO_THROW(inst = sample(s, seed)) << seed;
    const size_t obstacles = inst.objects.size() - 1;
    EXPECT_GE(obstacles, 2u) << seed;
    EXPECT_LE(obstacles, 4u) << seed;
    obstacle_counts.insert(obstacles);
    ASSERT_EQ(inst.targetIndex(), 0) << seed;
    const Eigen::Vector3d p = inst.objects[0].X_WO.translation();
    EXPECT_GE(p.x(), 0.45);
    EXPECT_LE(p.x(), 0.60);
    EXPECT_LE(std::abs(p.y()), 0.10);
    for (size_t i = 1; i < inst.objects.size(); ++i) {
      const ObjectInstance& o = inst.objects[i];
      EXPECT_TRUE(o.name.rfind("cylinder_obstacle_", 0) == 0 || o.name.rfind("box_obstacle_", 0) == 0)
          << o.name;
      EXPECT_GE(o.X_WO.translation().x(), 0.30);
      EXPECT_LE(o.X_WO.translation().x(), 0.70);
      EXPECT_LE(std::abs(o.X_WO.translation().y()), 0.30);
    }
  }
  EXPECT_EQ(obstacle_counts, (std::set<size_t>{2, 3, 4}));
}

TEST(BundledScenarioTest, CustomPickSpellsOutAPick) {
  if (!haveModel()) GTEST_SKIP() << "models/ur5e_gripper.xml is not in this tree";
  const Scenario s = loadScenario("scenarios/custom_pick.yaml");
  EXPECT_EQ(s.task.type, TaskType::kCustom);
  const std::vector<StageSpec>& st = s.task.stages;
  ASSERT_EQ(st.size(), 4u);
  EXPECT_EQ(st[0].type, StageType::kCurrentState);
  EXPECT_EQ(st[1].type, StageType::kGripper);
  EXPECT_EQ(st[1].text("width"), "open");
  EXPECT_EQ(st[2].type, StageType::kConnect);
  const StageSpec& grasp = st[3];
  EXPECT_EQ(grasp.type, StageType::kSerial);
  EXPECT_EQ(grasp.name, "grasp");
  std::vector<std::string> types;
  for (const StageSpec& c : grasp.children) types.push_back(stageTypeName(*c.type));
  EXPECT_EQ(types, (std::vector<std::string>{"move_relative", "compute_ik", "modify_planning_scene", "gripper",
                                             "modify_planning_scene", "modify_planning_scene", "move_relative"}));
  const StageSpec& approach = grasp.children[0];
  EXPECT_EQ(approach.vec("direction"), (std::vector<double>{0, 0, 1}));
  EXPECT_EQ(approach.text("frame", "world"), "tcp");
  EXPECT_EQ(approach.number("min_distance"), 0.10);
  EXPECT_EQ(approach.number("max_distance"), 0.15);
  ASSERT_EQ(grasp.children[1].children.size(), 1u);
  EXPECT_EQ(grasp.children[1].children[0].type, StageType::kGenerateGrasps);
  EXPECT_EQ(grasp.children[2].texts("allow"), (std::vector<std::string>{"fingers", "target"}));
  EXPECT_EQ(grasp.children[3].text("width"), "close");
  EXPECT_EQ(grasp.children[4].text("attach"), "target");
  EXPECT_EQ(grasp.children[5].texts("allow"), (std::vector<std::string>{"target", "table"}));
  const StageSpec& lift = grasp.children[6];
  EXPECT_EQ(lift.text("frame", "world"), "world");
  EXPECT_EQ(lift.number("min_distance"), 0.10);
  EXPECT_EQ(lift.number("max_distance"), 0.15);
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
}  // namespace graspsim::scenario

// A place region that reaches nearer the table's edge than the target's radius: the verdict
// matrix's place_failed scenario, whose can falls off the table, is warned about at its region.
TEST(ScenarioPlaceRegionTest, ARegionAtTheTablesEdgeWarnsThatTheTargetMayTipOff) {
  using graspsim::scenario::loadScenario;
  const graspsim::scenario::Scenario s = loadScenario("tests/fixtures/verdicts/place_failed.yaml");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("place_failed.yaml:49:13: warning: 'task.place.region' comes within 0 m of the "
                               "table's edge, less than the footprint radius of 'can' (0.035 m)"),
            std::string::npos)
      << s.warnings[0];
  EXPECT_TRUE(loadScenario("scenarios/pick_place_cylinder.yaml").warnings.empty());
}
