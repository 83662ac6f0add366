// Users' robot models: the prepared MJCF (robot_files/robot_file), robot.names, and the checks of the
// arm's joints and actuators at scene compile (sim/scene).
#include "robot_files/robot_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "scenario/object_mesh.h"
#include "sim/scene.h"
#include "support/files.h"
#include "support/fixture_robots.h"

namespace graspsim::robot_files {

using sim::ArmVector;
using sim::Scene;
using sim::SceneError;
using sim::World;

using scenario::MeshAxes;
using scenario::RobotSpec;
using scenario::Scenario;
using scenario::ScenarioError;
using scenario::TriangleMesh;
using scenario::loadScenario;
using scenario::readMesh;
namespace {

namespace fs = std::filesystem;

class RobotFileTest : public graspsim::testing::TempDirTest {
 protected:

  // scenarios/pick_cylinder.yaml with its robot section replaced, written to DIR/scenario.yaml.
  std::string scenarioWithRobot(const std::string& robot_section) {
    std::string text = graspsim::testing::readText(std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/pick_cylinder.yaml");
    const size_t start = text.find("robot:"), end = text.find("gripper:");
    return write("scenario.yaml", text.substr(0, start) + robot_section + "\n" + text.substr(end));
  }

  // Scene::compile's error for the scenario, or "" if it compiles.
  static std::string compileError(const std::string& scenario_path) {
    const Scenario s = loadScenario(scenario_path);
    try {
      Scene::compile(sample(s, 1));
    } catch (const SceneError& e) {
      return e.what();
    }
    return "";
  }

  // loadScenario's error for the scenario, or "" if it loads.
  static std::string loadError(const std::string& scenario_path) {
    try {
      loadScenario(scenario_path);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  }

  // The bundled model with `from` replaced by `to`, in DIR/robot.xml.
  std::string bundledWith(const std::string& from, const std::string& to) {
    std::string text = graspsim::testing::readText(std::string(GRASPSIM_SOURCE_DIR) + "/models/ur5e_gripper.xml");
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return write("robot.xml", text);
  }

};

int lineCount(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n')) + (text.empty() ? 0 : 1);
}

TEST_F(RobotFileTest, KeywordsNewerThanMujoco22AreErrorsAtTheirLinesWithTheReplacement) {
  write("inc.xml",
        "<mujoco>\n"
        "  <actuator>\n"
        "    <position joint=\"j\" kp=\"10\" kv=\"1\"/>\n"
        "  </actuator>\n"
        "</mujoco>\n");
  RobotSpec robot;
  robot.model = write("robot.xml",
                      "<mujoco>\n"
                      "  <option integrator=\"implicitfast\"/>\n"
                      "  <include file=\"inc.xml\"/>\n"
                      "  <worldbody><frame/></worldbody>\n"
                      "</mujoco>\n");
  try {
    prepareRobotFile(robot);
    FAIL() << "expected RobotFileError";
  } catch (const RobotFileError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(robot.model + ":2: error: integrator=\"implicitfast\" of <option> is newer than MuJoCo 2.2; "
                     "use integrator=\"implicit\""),
              std::string::npos)
        << m;
    EXPECT_NE(m.find((dir_ / "inc.xml").string() + ":3: error: attribute 'kv' of <position> is newer than MuJoCo 2.2"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find(robot.model + ":4: error: <frame> is not an element of MuJoCo 2.2"), std::string::npos) << m;
    EXPECT_EQ(lineCount(m), 3) << m;
  }
}

TEST_F(RobotFileTest, BrokenXmlACycleAndAUrdfAreErrorsNamingTheFile) {
  RobotSpec robot;
  robot.model = write("broken.xml", "<mujoco>\n  <worldbody>\n</mujoco>\n");
  EXPECT_THROW(
      {
        try {
          prepareRobotFile(robot);
        } catch (const RobotFileError& e) {
          EXPECT_NE(std::string(e.what()).find(robot.model + ":"), std::string::npos) << e.what();
          EXPECT_NE(std::string(e.what()).find("not well-formed XML"), std::string::npos) << e.what();
          throw;
        }
      },
      RobotFileError);
  robot.model = write("loop.xml", "<mujoco>\n  <include file=\"loop.xml\"/>\n</mujoco>\n");
  try {
    prepareRobotFile(robot);
    FAIL();
  } catch (const RobotFileError& e) {
    EXPECT_NE(std::string(e.what()).find(":2: error: '" + robot.model + "' includes itself"), std::string::npos)
        << e.what();
  }
  robot.model = write("sdf.xml", "<sdf version=\"1.6\"/>\n");
  try {
    prepareRobotFile(robot);
    FAIL();
  } catch (const RobotFileError& e) {
    EXPECT_NE(std::string(e.what()).find(":1: error: a robot model's root element is <mujoco> (MJCF) or <robot> (URDF), got <sdf>"),
              std::string::npos)
        << e.what();
  }
}

// A URDF is converted: motors named after their joints with +-effort, graspsim's gripper drive
// on the named fingers, the bundled pads' contact on the named pad geoms, a note per default.
// One with lint errors is refused with them, at their lines.
TEST_F(RobotFileTest, AUrdfIsConvertedAndOneWithLintErrorsIsRefused) {
  const Scenario s = loadScenario(graspsim::testing::scenarioPath("pick_cylinder_ur5e_urdf.yaml"));
  const RobotFile f = prepareRobotFile(s.robot);
  EXPECT_NE(f.xml.find("<motor name=\"joint_1\" joint=\"joint_1\" ctrllimited=\"true\" ctrlrange=\"-150 150\"/>"),
            std::string::npos)
      << f.xml;
  EXPECT_EQ(f.xml.find("<motor name=\"left_slide\""), std::string::npos);
  EXPECT_NE(f.xml.find("name=\"hand_motor\" tendon=\"graspsim_gripper_width\""), std::string::npos);
  EXPECT_NE(f.xml.find("<geom name=\"left_pad\" type=\"box\""), std::string::npos);
  EXPECT_EQ(f.notes.size(), 8u);  // six arm joints and two fingers: armature and damping
  const auto scene = Scene::compile(sample(s, 1));
  const mjModel* m = scene->model();
  EXPECT_EQ(scene->armTorqueLimits(), (ArmVector(6) << 150, 150, 150, 28, 28, 28).finished());
  EXPECT_NEAR(scene->maxGripperWidth(), 0.085, 1e-12);
  EXPECT_EQ(m->geom_condim[scene->ids().pad_left_geom], 4);
  EXPECT_EQ(m->geom_priority[scene->ids().pad_right_geom], 1);

  RobotSpec bad;
  bad.model = graspsim::testing::lintTrapPath("zero_effort.urdf");
  bad.packages = graspsim::testing::lintTrapPackages();
  try {
    prepareRobotFile(bad);
    FAIL();
  } catch (const RobotFileError& e) {
    EXPECT_NE(std::string(e.what()).find("zero_effort.urdf:60: error: joint 'joint_4' has a zero or missing effort"),
              std::string::npos)
        << e.what();
  }
}

// The fixture has a relative meshdir, an include, a keyframe and its TCP as a body and an
// offset: the prepared document has none of these left, and its mesh paths are the fixture's
// files whatever the working directory.
TEST_F(RobotFileTest, IncludesMeshPathsKeyframesAndBodyFramesArePrepared) {
  const Scenario& s = graspsim::testing::yframesScenario();
  const RobotFile f = prepareRobotFile(s.robot);
  EXPECT_EQ(f.xml.find("<include"), std::string::npos);
  EXPECT_EQ(f.xml.find("<keyframe"), std::string::npos);
  EXPECT_EQ(f.xml.find("meshdir"), std::string::npos);
  EXPECT_NE(f.xml.find("file=\"" + graspsim::testing::modelPath("ur5e_yframes/meshes/wrist_1.obj") + "\""),
            std::string::npos);
  EXPECT_NE(f.xml.find("hand_motor"), std::string::npos);  // from hand.xml
  EXPECT_EQ(f.tcp_site, "graspsim_tcp");
  EXPECT_EQ(f.flange_site, "graspsim_flange");
  ASSERT_EQ(f.notes.size(), 1u);
  EXPECT_NE(f.notes[0].find("ur5e_yframes.xml:"), std::string::npos) << f.notes[0];
  EXPECT_NE(f.notes[0].find("note: the model's <keyframe> (1 keys) is not used"), std::string::npos) << f.notes[0];

  const fs::path cwd = fs::current_path();
  fs::current_path(dir_);
  const auto scene = Scene::compile(sample(s, 1));
  fs::current_path(cwd);
  const mjModel* m = scene->model();
  EXPECT_EQ(m->nmesh, 9);  // the base and 8 link meshes
  // The TCP site is 0.115 m along the hand's z, as the scenario says.
  const int site = scene->ids().tcp_site;
  EXPECT_EQ(m->site_bodyid[site], mj_name2id(m, mjOBJ_BODY, "hand"));
  EXPECT_NEAR(m->site_pos[3 * site + 2], 0.115, 1e-12);
}

// Meshes MuJoCo 2.2 cannot read (PLY, Collada here) are read through assimp as written and
// given inline: the arm compiles with the same geometry as with its OBJ files, from an MJCF and
// from a URDF.
std::string asPly(const TriangleMesh& m) {
  std::ostringstream x;
  x.precision(9);
  x << "ply\nformat ascii 1.0\nelement vertex " << m.vertices.size()
    << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << m.faces.size()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Eigen::Vector3d& v : m.vertices) x << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const Eigen::Vector3i& f : m.faces) x << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  return x.str();
}

// Declared y up: read as written all the same (a link's mesh is in the link's frame).
std::string asCollada(const TriangleMesh& m) {
  std::ostringstream x;
  x.precision(9);
  x << "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">"
    << "<asset><up_axis>Y_UP</up_axis></asset><library_geometries><geometry id=\"g\"><mesh><source id=\"p\">"
    << "<float_array id=\"pa\" count=\"" << 3 * m.vertices.size() << "\">";
  for (const Eigen::Vector3d& v : m.vertices) x << v.x() << " " << v.y() << " " << v.z() << " ";
  x << "</float_array><technique_common><accessor source=\"#pa\" count=\"" << m.vertices.size()
    << "\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
    << "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source><vertices id=\"v\">"
    << "<input semantic=\"POSITION\" source=\"#p\"/></vertices><triangles count=\"" << m.faces.size()
    << "\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/><p>";
  for (const Eigen::Vector3i& f : m.faces) x << f[0] << " " << f[1] << " " << f[2] << " ";
  x << "</p></triangles></mesh></geometry></library_geometries><library_visual_scenes><visual_scene id=\"s\">"
    << "<node id=\"n\"><instance_geometry url=\"#g\"/></node></visual_scene></library_visual_scenes>"
    << "<scene><instance_visual_scene url=\"#s\"/></scene></COLLADA>\n";
  return x.str();
}

TEST_F(RobotFileTest, MeshFormatsMuJoCoCannotReadAreGivenInline) {
  const fs::path fixture = graspsim::testing::modelPath("ur5e_yframes");
  const fs::path copy = dir_ / "ur5e_yframes";
  fs::copy(fixture, copy, fs::copy_options::recursive);
  const TriangleMesh wrist = readMesh((copy / "meshes/wrist_1.obj").string(), MeshAxes::kAsWritten);
  const TriangleMesh upper = readMesh((copy / "meshes/upper_arm.obj").string(), MeshAxes::kAsWritten);
  const TriangleMesh shoulder = readMesh((copy / "meshes/shoulder.obj").string(), MeshAxes::kAsWritten);
  write("ur5e_yframes/meshes/wrist_1.ply", asPly(wrist));
  write("ur5e_yframes/meshes/upper_arm.dae", asCollada(upper));
  write("ur5e_yframes/meshes/shoulder.ply", asPly(shoulder));
  const auto edit = [&](const std::string& file, const std::vector<std::pair<std::string, std::string>>& changes) {
    std::ifstream in(copy / file);
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    for (const auto& [from, to] : changes) {
      for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
        s.replace(at, from.size(), to);
      }
    }
    std::ofstream(copy / file) << s;
  };
  edit("ur5e_yframes.xml", {{"wrist_1.obj", "wrist_1.ply"}, {"upper_arm.obj", "upper_arm.dae"}});
  edit("ur5e_yframes.urdf", {{"shoulder.obj", "shoulder.ply"}});

  const Scenario& original = graspsim::testing::yframesScenario();
  Scenario mjcf = original;
  mjcf.robot.model = (copy / "ur5e_yframes.xml").string();
  const RobotFile prepared = prepareRobotFile(mjcf.robot);
  EXPECT_EQ(prepared.xml.find("wrist_1.ply"), std::string::npos);
  EXPECT_EQ(prepared.xml.find("upper_arm.dae"), std::string::npos);
  EXPECT_NE(prepared.xml.find("vertex=\""), std::string::npos);
  const auto bound = [](const Scene& scene, const char* geom) {
    return scene.model()->geom_rbound[mj_name2id(scene.model(), mjOBJ_GEOM, geom)];
  };
  const auto before = Scene::compile(sample(original, 1));
  const auto after = Scene::compile(sample(mjcf, 1));
  for (const char* geom : {"wrist_1", "upper_arm"}) {
    SCOPED_TRACE(geom);
    EXPECT_GT(bound(*before, geom), 0.03);
    EXPECT_NEAR(bound(*after, geom), bound(*before, geom), 1e-5);
  }

  const Scenario urdf_original = loadScenario(graspsim::testing::scenarioPath("pick_cylinder_ur5e_urdf.yaml"));
  Scenario urdf = urdf_original;
  urdf.robot.model = (copy / "ur5e_yframes.urdf").string();
  urdf.robot.packages["ur5e_yframes"] = copy.string();
  const auto urdf_before = Scene::compile(sample(urdf_original, 1));
  const auto urdf_after = Scene::compile(sample(urdf, 1));
  EXPECT_EQ(urdf_after->model()->nmesh, urdf_before->model()->nmesh);
  for (int g = 0; g < urdf_before->model()->ngeom; ++g) {
    EXPECT_NEAR(urdf_after->model()->geom_rbound[g], urdf_before->model()->geom_rbound[g], 1e-5) << g;
  }
}

// A URDF's <visual> geometry is what the camera draws (group 1, touching nothing, massless);
// its <collision> geometry collides unseen (group 3) where the link has a visual.
TEST_F(RobotFileTest, UrdfVisualsAreDrawnAndItsCollisionsCollideUnseen) {
  const Scenario urdf = loadScenario(graspsim::testing::scenarioPath("pick_cylinder_ur5e_urdf.yaml"));
  const auto scene = Scene::compile(sample(urdf, 1));
  const mjModel* m = scene->model();
  int visuals = 0, hidden = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!scene->isRobotBody(m->geom_bodyid[g])) continue;
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (name != nullptr && std::string(name).find("_visual_") != std::string::npos) {
      ++visuals;
      EXPECT_EQ(m->geom_contype[g], 0) << name;
      EXPECT_EQ(m->geom_conaffinity[g], 0) << name;
      EXPECT_EQ(m->geom_group[g], 1) << name;
    } else if (m->geom_group[g] == 3) {
      ++hidden;
      EXPECT_EQ(m->geom_contype[g], 1) << (name ? name : "");
    }
  }
  EXPECT_EQ(visuals, 9);  // the base and the arm links; the hand and fingers have collision boxes only, drawn
  EXPECT_GE(hidden, 9);
  // The masses are the links' inertials, whatever the visuals.
  const int forearm = mj_name2id(m, mjOBJ_BODY, "link_3");
  ASSERT_GE(forearm, 0);
  EXPECT_GT(m->body_mass[forearm], 0.5);
}

// A mesh assimp cannot read is an error at the model's line, naming the file.
TEST_F(RobotFileTest, AnUnreadableForeignMeshNamesTheModelLineAndTheFile) {
  const fs::path copy = dir_ / "ur5e_yframes";
  fs::copy(graspsim::testing::modelPath("ur5e_yframes"), copy, fs::copy_options::recursive);
  write("ur5e_yframes/meshes/wrist_1.glb", "not a glTF file");
  std::ifstream in(copy / "ur5e_yframes.xml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  s.replace(s.find("wrist_1.obj"), 11, "wrist_1.glb");
  std::ofstream(copy / "ur5e_yframes.xml") << s;
  Scenario scenario = graspsim::testing::yframesScenario();
  scenario.robot.model = (copy / "ur5e_yframes.xml").string();
  try {
    prepareRobotFile(scenario.robot);
    FAIL() << "no error";
  } catch (const RobotFileError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("ur5e_yframes.xml:"), std::string::npos) << what;
    EXPECT_NE(what.find("wrist_1.glb': cannot be read"), std::string::npos) << what;
  }
}

// Servos become motors with their forcerange; the joint without armature gets the default;
// each change is a note at the scenario line that names the part.
TEST_F(RobotFileTest, ServosAreUsedAsMotorsAndMissingArmatureIsSetWithNotes) {
  const auto scene = graspsim::testing::sceneOf(graspsim::testing::yframesScenario());
  const mjModel* m = scene->model();
  for (int i = 0; i < 6; ++i) {
    const int a = scene->ids().arm_actuator[i];
    EXPECT_EQ(m->actuator_biastype[a], mjBIAS_NONE);
    EXPECT_EQ(m->actuator_gainprm[mjNGAIN * a], 1.0);
    EXPECT_EQ(m->dof_armature[scene->ids().arm_dof[i]], 0.1);
  }
  EXPECT_EQ(scene->armTorqueLimits(), (ArmVector(6) << 150, 150, 150, 28, 28, 28).finished());
  int servo_notes = 0, armature_notes = 0, finger_notes = 0;
  for (const std::string& n : scene->notes()) {
    // Each at the line of the key that names the part: joints 11, actuators 12, fingers 18.
    const auto at = [&](const char* text, const char* line) {
      const bool found = n.find(text) != std::string::npos;
      if (found) {
        EXPECT_NE(n.find(std::string("pick_cylinder_ur5e_yframes.yaml:") + line), std::string::npos) << n;
      }
      return found;
    };
    servo_notes += at("is a servo; graspsim drives the arm with torques", "12:");
    armature_notes += at("joint 'joint_6' has no armature; set to 0.1 kg m^2", "11:");
    finger_notes += at("its limit is made stiff", "18:");
  }
  EXPECT_EQ(servo_notes, 6);
  EXPECT_EQ(armature_notes, 1);
  // The fixture's fingers have MuJoCo's soft default limits; the scene makes them hold.
  EXPECT_EQ(finger_notes, 2);
  for (const int dof : {scene->ids().finger_left_dof, scene->ids().finger_right_dof}) {
    const int joint = m->dof_jntid[dof];
    EXPECT_EQ(m->jnt_solref[mjNREF * joint], 0.002);
    EXPECT_EQ(m->jnt_solimp[mjNIMP * joint], 0.99);
  }
}

// Every missing name at once, each at the YAML place of its key, or at the robot section for
// a default (the bundled name) that the model does not have.
TEST_F(RobotFileTest, EveryMissingNameIsListedAtItsYamlLine) {
  const std::string model = graspsim::testing::modelPath("ur5e_yframes/ur5e_yframes.xml");
  const std::string path = scenarioWithRobot(
      "robot:\n"
      "  model: " + model + "\n"
      "  base: {position: [0, 0, 0], yaw_deg: 180}\n"
      "  home: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]\n"
      "  names:\n"
      "    joints: [joint_1, nope, joint_3, joint_4, joint_5, joint_6]\n"
      "    base: base\n"
      "    tcp: {body: no_such_body, offset: [0, 0, 0.1]}\n"
      "    gripper: {body: hand, joints: [left_slide, right_slide], bodies: [left_finger, right_finger],\n"
      "              pads: [nada, right_pad], actuator: hand_motor}\n");
  const std::string error = compileError(path);
  const std::string robot = "the robot model (" + model + ") has no ";
  EXPECT_NE(error.find(path + ":12:23: error: " + robot + "joint named 'nope' ('robot.names.joints[1]')"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find(path + ":16:22: error: " + robot + "geom named 'nada' ('robot.names.gripper.pads[0]')"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find(path + ":14:10: error: " + robot + "body named 'no_such_body' ('robot.names.tcp.body')"),
            std::string::npos)
      << error;
  for (const char* actuator : {"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"}) {
    EXPECT_NE(error.find(path + ":8:3: error: " + robot + "actuator named '" + actuator +
                         "' (the default of 'robot.names.actuators["),
              std::string::npos)
        << error;
  }
  EXPECT_EQ(error.find("site named 'graspsim_tcp'"), std::string::npos) << error;  // the body is the problem
  EXPECT_NE(error.find("site named 'flange' (the default of 'robot.names.flange'"), std::string::npos) << error;
  EXPECT_EQ(lineCount(error), 10) << error;
}

TEST_F(RobotFileTest, WrongKindsOfJointsAndActuatorsAreErrors) {
  // A finger slide as an arm joint, the gripper's tendon motor as an arm actuator, and a servo
  // with no forcerange to take as its torque limit.
  const std::string model = bundledWith("<motor name=\"wrist_3\" joint=\"wrist_3_joint\" class=\"ur5e\" ctrlrange=\"-28 28\"/>",
                                        "<position name=\"wrist_3\" joint=\"wrist_3_joint\" kp=\"100\"/>");
  const std::string path = scenarioWithRobot(
      "robot:\n"
      "  model: " + model + "\n"
      "  home: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]\n"
      "  names:\n"
      "    joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, finger_left_joint, wrist_3_joint]\n"
      "    actuators: [gripper, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3]\n");
  const std::string error = compileError(path);
  EXPECT_NE(error.find(":11:83: error: joint 'finger_left_joint' is not a hinge"), std::string::npos) << error;
  EXPECT_NE(error.find(":12:17: error: actuator 'gripper' does not drive joint 'shoulder_pan_joint' directly"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("actuator 'wrist_3' is a servo (position or velocity), not a torque motor, and has no forcerange"),
            std::string::npos)
      << error;
  EXPECT_EQ(lineCount(error), 3) << error;
}

// The arm's joint count is robot.names.joints': the actuators and the home follow it, and a
// seven-joint arm compiles with all seven driven.
TEST_F(RobotFileTest, TheArmHasAsManyJointsAsItsNamesList) {
  const std::string seven = GRASPSIM_SOURCE_DIR "/models/generic7r/generic7r.xml";
  const std::string names =
      "    tcp: tool_tip\n"
      "    flange: flange_site\n"
      "    base: base\n"
      "    gripper: {body: hand, joints: [left_slide, right_slide], bodies: [left_finger, right_finger],\n"
      "              pads: [left_pad, right_pad], actuator: hand_motor}\n";
  // The seven-joint fixture with the given home, other robot keys and joint (and actuator) names.
  const auto seven_arm = [&](const std::string& home, const std::string& extra, const std::string& arm_names) {
    return scenarioWithRobot("robot:\n  model: " + seven + "\n  home: " + home + "\n" + extra + "  names:\n" +
                             arm_names + names);
  };
  const std::string seven_joints = "    joints: [joint_1, joint_2, joint_3, joint_4, joint_5, joint_6, joint_7]\n";
  const std::string eight_joints =
      "    joints: [joint_1, joint_2, joint_3, joint_4, joint_5, joint_6, joint_7, joint_7]\n";
  std::string m = loadError(seven_arm("[0, 0.49, 0, 1.66, 0, 1.97]", "",
                                      seven_joints + "    actuators: [motor_1, motor_2, motor_3, motor_4, motor_5, "
                                                     "motor_6]\n"));
  EXPECT_NE(m.find(":9:9: error: 'robot.home' must give one angle per arm joint: 6 values for the 7 joints"),
            std::string::npos) << m;
  EXPECT_NE(m.find(":12:16: error: 'robot.names.actuators' must name one actuator per arm joint: 6 actuators "
                   "for the 7 joints"), std::string::npos) << m;
  EXPECT_EQ(lineCount(m), 2) << m;

  m = loadError(seven_arm("[0, 0, 0, 0, 0, 0, 0, 0]", "", eight_joints));
  EXPECT_NE(m.find("'robot.home' must be a list of 6 or 7 numbers, got 8 elements"), std::string::npos) << m;
  EXPECT_NE(m.find("'robot.names.joints' must be a list of 6 or 7 names, got 8 elements"), std::string::npos) << m;

  // With the joint list in error the arm's size is unknown: the lists that follow it are not
  // checked against the bundled arm's six (which the user never wrote).
  m = loadError(seven_arm("[0, 0, 0, 0, 0, 0, 0]", "  gains: {kp: [1, 1, 1, 1, 1, 1, 1], kd: [1, 1, 1, 1, 1, 1, 1]}\n",
                          eight_joints));
  EXPECT_NE(m.find("'robot.names.joints' must be a list of 6 or 7 names, got 8 elements"), std::string::npos) << m;
  EXPECT_EQ(lineCount(m), 1) << m;

  // Seven joints and the default (six) actuators: the error says where the six come from.
  m = loadError(seven_arm("[0, 0, 0, 0, 0, 0, 0]", "", seven_joints));
  EXPECT_NE(m.find(":11:13: error: 'robot.names.joints' names 7 joints: 'robot.names.actuators' must then name "
                   "their actuators (its default names the bundled arm's 6)"),
            std::string::npos) << m;
  EXPECT_EQ(lineCount(m), 1) << m;

  const Scenario s = loadScenario(seven_arm(
      "[0, 0.49, 0, 1.66, 0, 1.97, 0.5]", "",
      seven_joints + "    actuators: [motor_1, motor_2, motor_3, motor_4, motor_5, motor_6, motor_7]\n"));
  const auto scene = Scene::compile(sample(s, 1));
  ASSERT_EQ(scene->armDof(), 7);
  EXPECT_EQ(scene->armTorqueLimits(), (ArmVector(7) << 150, 150, 150, 150, 28, 28, 28).finished());
  World world(scene);
  EXPECT_DOUBLE_EQ(world.armQ()[6], 0.5);
  EXPECT_THROW(world.setArmQ(ArmVector::Zero(6)), std::logic_error);
}

TEST_F(RobotFileTest, TheNamesSectionIsValidatedWithTheScenario) {
  const std::string path = scenarioWithRobot(
      "robot:\n"
      "  model: " GRASPSIM_SOURCE_DIR "/models/ur5e_gripper.xml\n"
      "  home: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]\n"
      "  names:\n"
      "    joints: [a, b, c]\n"
      "    tcp: {bdy: tool0}\n"
      "    hand: x\n");
  try {
    loadScenario(path);
    FAIL() << "expected ScenarioError";
  } catch (const ScenarioError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(":11:13: error: 'robot.names.joints' must be a list of 6 or 7 names, got 3 elements"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find(":12:11: error: unknown key 'robot.names.tcp.bdy'"), std::string::npos) << m;
    EXPECT_NE(m.find(":12:10: error: missing required key 'robot.names.tcp.body'"), std::string::npos) << m;
    EXPECT_NE(m.find(":13:5: error: unknown key 'robot.names.hand'"), std::string::npos) << m;
    EXPECT_EQ(lineCount(m), 4) << m;
  }
}

}  // namespace
}  // namespace graspsim::robot_files
