#include "robot_files/robot_lint.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/fixture_robots.h"

namespace graspsim::robot_files {
namespace {

namespace fs = std::filesystem;

std::string allOf(const LintReport& r) {
  std::string out;
  for (const LintFinding& f : r.findings) out += f.str() + "\n";
  return out;
}

// The project's own models and the fixtures lint clean (the fixture MJCF's keyframe is a note).
TEST(RobotLintTest, TheBundledModelsAndTheFixturesAreClean) {
  for (const std::string& path : {std::string(GRASPSIM_SOURCE_DIR) + "/models/ur5e.urdf",
                                  std::string(GRASPSIM_SOURCE_DIR) + "/models/ur5e_gripper.xml",
                                  graspsim::testing::modelPath("ur5e_yframes/ur5e_yframes.urdf"),
                                  graspsim::testing::modelPath("generic6r/generic6r.xml")}) {
    const LintReport r = lintRobotFile(path);
    EXPECT_TRUE(r.readable) << path;
    EXPECT_TRUE(r.findings.empty()) << path << "\n" << allOf(r);
  }
  const LintReport mjcf = lintRobotFile(graspsim::testing::modelPath("ur5e_yframes/ur5e_yframes.xml"));
  EXPECT_EQ(mjcf.kind, "MJCF");
  EXPECT_EQ(mjcf.errors(), 0) << allOf(mjcf);
  ASSERT_EQ(mjcf.findings.size(), 1u) << allOf(mjcf);
  EXPECT_NE(mjcf.findings[0].str().find("ur5e_yframes.xml:91: note: the model's <keyframe>"), std::string::npos);
}

// Each variant of the bundled URDF-frames UR5e (tools/make_robots.py) holds one trap: its message
// at its line, with its severity, and nothing else at that severity.
TEST(RobotLintTest, EachTrapGivesItsMessageAtItsLine) {
  const std::string dir = graspsim::testing::lintTrapPath("");
  LintOptions options;
  options.packages = graspsim::testing::lintTrapPackages();
  std::ifstream tsv(dir + "expected.tsv");
  int cases = 0;
  for (std::string row; std::getline(tsv, row);) {
    if (row.empty() || row[0] == '#') continue;
    std::istringstream fields(row);
    std::string file, line, severity, fragment;
    std::getline(fields, file, '\t');
    std::getline(fields, line, '\t');
    std::getline(fields, severity, '\t');
    std::getline(fields, fragment);
    const LintReport r = lintRobotFile(dir + file, options);
    ASSERT_TRUE(r.readable) << file;
    const std::string expected = dir + file + ":" + line + ": " + severity + ": ";
    bool found = false;
    for (const LintFinding& f : r.findings) found |= f.str().rfind(expected, 0) == 0 && f.message.find(fragment) != std::string::npos;
    EXPECT_TRUE(found) << "expected " << expected << "..." << fragment << "\ngot\n" << allOf(r);
    EXPECT_EQ(r.errors() > 0, severity == "error") << file << "\n" << allOf(r);
    ++cases;
  }
  EXPECT_EQ(cases, 15);
}

TEST(RobotLintTest, UnreadableFilesAndMujocoErrors) {
  const fs::path dir = fs::temp_directory_path() / "graspsim_lint_test";
  fs::create_directories(dir);
  const auto write = [&dir](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  EXPECT_FALSE(lintRobotFile(dir.string()).readable);
  EXPECT_FALSE(lintRobotFile(write("a.xml", "not xml at all")).readable);
  const LintReport other = lintRobotFile(write("b.xml", "<sdf version='1.6'/>"));
  EXPECT_FALSE(other.readable);
  EXPECT_NE(allOf(other).find("neither a URDF (<robot>) nor an MJCF (<mujoco>)"), std::string::npos) << allOf(other);
  // Well-formed MJCF that MuJoCo 2.2 refuses: a range without limited (autolimits is off in 2.2).
  const LintReport refused = lintRobotFile(
      write("c.xml", "<mujoco>\n<worldbody><body><joint name='j' range='0 1'/><geom size='.1'/></body></worldbody>\n</mujoco>\n"));
  EXPECT_TRUE(refused.readable);
  EXPECT_EQ(refused.errors(), 1) << allOf(refused);
  EXPECT_NE(allOf(refused).find("MuJoCo 2.2 does not compile it"), std::string::npos) << allOf(refused);
  // An unknown number in a URDF attribute is an error at its line.
  const LintReport bad_number = lintRobotFile(write(
      "d.urdf", "<robot name='r'>\n<link name='a'/>\n<link name='b'><inertial><mass value='x'/>"
                "<inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial></link>\n"
                "<joint name='j' type='continuous'><parent link='a'/><child link='b'/><limit effort='1' velocity='1'/></joint>\n"
                "</robot>\n"));
  EXPECT_NE(allOf(bad_number).find("d.urdf:3: error: attribute 'value' of <mass> must be 1 finite number, got 'x'"),
            std::string::npos)
      << allOf(bad_number);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace graspsim::robot_files
