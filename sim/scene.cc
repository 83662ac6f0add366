#include "sim/scene.h"

#include "common/mjcf_text.h"
#include "robot_files/robot_file.h"
#include "scenario/object_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

namespace graspsim::sim {

using robot_files::RobotFile;
using robot_files::compileRobotAlone;
using robot_files::compileScene;
using robot_files::kRobotFileName;
using robot_files::prepareRobotFile;
using scenario::CameraInstance;
using scenario::CameraSpec;
using scenario::InlineMesh;
using scenario::MassProperties;
using scenario::ObjectInstance;
using scenario::RobotFrame;
using scenario::RobotNames;
using scenario::RobotSpec;
using scenario::Scenario;
using scenario::SceneInstance;
using scenario::ShapeKind;
using scenario::TriangleMesh;
using scenario::inlineMesh;
namespace {

using common::mjcf::num;
using common::mjcf::shortNum;
using common::mjcf::attr;

constexpr const char* kTableGeom = "table";

std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string quat(const Eigen::Quaterniond& q) {
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

std::string rgba(const std::array<float, 4>& c) {
  return num(c[0]) + " " + num(c[1]) + " " + num(c[2]) + " " + num(c[3]);
}

// Mesh objects. Each instance has its own assets (copies draw their own scale), given inline:
// MuJoCo 2.2 reads only OBJ and STL files, assimp read the rest.
std::string meshAsset(std::size_t object, int part) {
  return "graspsim_object_" + std::to_string(object) + (part < 0 ? "" : "_part_" + std::to_string(part));
}

std::string collisionGeomName(const ObjectInstance& o, std::size_t part) {
  return o.name + "_part_" + std::to_string(part);
}

// The geoms of an object that touch others: the object's own, or a mesh's convex parts.
std::vector<std::string> collisionGeomNames(const ObjectInstance& o) {
  if (o.shape != ShapeKind::kMesh || o.mesh->parts.empty()) return {o.name};
  std::vector<std::string> out;
  for (std::size_t k = 0; k < o.mesh->parts.size(); ++k) out.push_back(collisionGeomName(o, k));
  return out;
}

std::string meshElement(const std::string& name, const TriangleMesh& mesh, double scale) {
  const InlineMesh data = inlineMesh(mesh, scale);
  return "    <mesh name=\"" + name + "\" vertex=\"" + data.vertex + "\" face=\"" + data.face + "\"/>\n";
}

std::string meshAssets(const SceneInstance& inst) {
  std::string text;
  for (std::size_t i = 0; i < inst.objects.size(); ++i) {
    const ObjectInstance& o = inst.objects[i];
    if (o.shape != ShapeKind::kMesh) continue;
    text += meshElement(meshAsset(i, -1), o.mesh->visual, o.scale);
    for (std::size_t k = 0; k < o.mesh->parts.size(); ++k) {
      text += meshElement(meshAsset(i, static_cast<int>(k)), o.mesh->parts[k], o.scale);
    }
  }
  return text.empty() ? text : "  <asset>\n" + text + "  </asset>\n";
}

// The body's mass properties from the mesh's solid (object_mesh.h), scaled: the geoms' own are
// MuJoCo 2.2's, which overcount a concave mesh's volume.
std::string meshInertial(const ObjectInstance& o) {
  const MassProperties& solid = o.mesh->solid;
  const double s = o.scale;
  const Eigen::Matrix3d I = o.mass / solid.volume * s * s * solid.inertia;
  return "      <inertial pos=\"" + vec(solid.centroid * s) + "\" mass=\"" + num(o.mass) + "\" fullinertia=\"" +
         num(I(0, 0)) + " " + num(I(1, 1)) + " " + num(I(2, 2)) + " " + num(I(0, 1)) + " " + num(I(0, 2)) + " " +
         num(I(1, 2)) + "\"/>\n";
}

// The parts of the scene that are not the robot: options, lights, table, objects, cameras.
// A pad the robot file does not have gets no pairs (resolveIds reports the name).
std::string composeXml(const SceneInstance& inst, const RobotFile& robot_file) {
  const Scenario& sc = *inst.scenario;
  int off_w = 640, off_h = 480;
  for (const CameraInstance& c : inst.cameras) {
    off_w = std::max(off_w, c.width);
    off_h = std::max(off_h, c.height);
  }
  const double table_thickness = inst.table_thickness + inst.table_top_padding;
  const Eigen::Vector3d table_pos(sc.table.center_xy[0], sc.table.center_xy[1],
                                  sc.table.height + inst.table_top_padding - table_thickness / 2);

  std::ostringstream x;
  x << "<mujoco model=\"graspsim_" << attr(sc.name) << "\">\n"
    << "  <include file=\"" << kRobotFileName << "\"/>\n"
    << meshAssets(inst)
    // 1 kHz; elliptic cones and noslip iterations keep held objects from creeping.
    << "  <option timestep=\"0.001\" cone=\"elliptic\" impratio=\"10\" noslip_iterations=\"3\"/>\n"
    << "  <size nconmax=\"200\" njmax=\"1000\"/>\n"
    << "  <visual>\n"
    << "    <global offwidth=\"" << off_w << "\" offheight=\"" << off_h << "\"/>\n"
    // No multisampling: depth must be the pixel centre's, not some sample's.
    << "    <quality shadowsize=\"2048\" offsamples=\"0\"/>\n"
    << "    <headlight ambient=\"0.35 0.35 0.35\" diffuse=\"0.5 0.5 0.5\" specular=\"0.1 0.1 0.1\"/>\n"
    << "  </visual>\n"
    << "  <worldbody>\n"
    << "    <light name=\"top\" pos=\"" << vec(table_pos + Eigen::Vector3d(0, 0, 2.5))
    << "\" dir=\"0 0 -1\" directional=\"false\" castshadow=\"true\" diffuse=\"0.6 0.6 0.6\"/>\n";
  if (inst.floor) {
    x << "    <geom name=\"floor\" type=\"plane\" pos=\"0 0 " << num(sc.table.height - 0.75)
      << "\" size=\"3 3 0.1\" rgba=\"0.35 0.37 0.40 1\"/>\n";
  }
  x << "    <geom name=\"table\" type=\"box\" pos=\"" << vec(table_pos) << "\" size=\""
    << num(sc.table.size[0] / 2) << " " << num(sc.table.size[1] / 2) << " "
    << num(table_thickness / 2) << "\" rgba=\"0.78 0.72 0.62 1\"/>\n";

  for (std::size_t i = 0; i < inst.objects.size(); ++i) {
    const ObjectInstance& o = inst.objects[i];
    const Eigen::Quaterniond q(o.X_WO.rotation());
    x << "    <body name=\"" << attr(o.name) << "\" pos=\"" << vec(o.X_WO.translation()) << "\" quat=\""
      << quat(q) << "\">\n";
    if (!o.fixed) x << "      <freejoint name=\"" << attr(o.name) << "\"/>\n";
    const std::string material = " condim=\"4\" friction=\"" + num(o.friction) + " 0.01 0.001\" rgba=\"" + rgba(o.rgba) + "\"";
    if (o.shape == ShapeKind::kMesh) {
      x << meshInertial(o) << "      <geom name=\"" << attr(o.name) << "\" type=\"mesh\" mesh=\"" << meshAsset(i, -1)
        << "\"" << material;
      // With convex parts the visual mesh only shows: the parts collide, unseen (group 3 is
      // not drawn by default).
      if (!o.mesh->parts.empty()) x << " contype=\"0\" conaffinity=\"0\"";
      x << "/>\n";
      for (std::size_t k = 0; k < o.mesh->parts.size(); ++k) {
        x << "      <geom name=\"" << attr(collisionGeomName(o, k)) << "\" type=\"mesh\" mesh=\""
          << meshAsset(i, static_cast<int>(k)) << "\" group=\"3\"" << material << "/>\n";
      }
    } else {
      x << "      <geom name=\"" << attr(o.name) << "\" ";
      if (o.shape == ShapeKind::kCylinder) {
        x << "type=\"cylinder\" size=\"" << num(o.radius) << " " << num(o.height / 2) << "\"";
      } else {
        x << "type=\"box\" size=\"" << num(o.size.x() / 2) << " " << num(o.size.y() / 2) << " "
          << num(o.size.z() / 2) << "\"";
      }
      x << " mass=\"" << num(o.mass) << "\"" << material << "/>\n";
    }
    x << "    </body>\n";
  }

  for (const CameraInstance& c : inst.cameras) {
    // MuJoCo cameras look along -z with y up; the optical frame has z forward and y down.
    const Eigen::Matrix3d R = c.X_WC.rotation();
    const Eigen::Vector3d x_axis = R.col(0), y_axis = -R.col(1);
    x << "    <camera name=\"" << attr(c.name) << "\" pos=\"" << vec(c.X_WC.translation())
      << "\" xyaxes=\"" << vec(x_axis) << " " << vec(y_axis) << "\" fovy=\"" << num(c.fovy_deg)
      << "\"/>\n";
  }
  x << "  </worldbody>\n";
  // An object's friction is the friction of its contacts with the pads and the table: explicit
  // pairs, whose parameters Scene::compile fills in (see objectContactPairs). Without them MuJoCo
  // takes the higher-priority pads' friction (or the larger of two equal priorities) and the
  // object's setting changes nothing.
  bool any = false;
  for (const ObjectInstance& o : inst.objects) {
    if (o.fixed) continue;
    if (!any) x << "  <contact>\n";
    any = true;
    const RobotNames& names = sc.robot.names;
    for (const std::string& geom : collisionGeomNames(o)) {
      for (const std::string& other : {names.pads[0], names.pads[1], std::string(kTableGeom)}) {
        if (other != kTableGeom && robot_file.geom_names.count(other) == 0) continue;
        x << "    <pair geom1=\"" << attr(other) << "\" geom2=\"" << attr(geom) << "\"/>\n";
      }
    }
  }
  if (any) x << "  </contact>\n";
  x << "</mujoco>\n";
  return x.str();
}

// The parameters of the explicit object pairs: sliding friction from the object (both tangent
// directions), everything else from the other geom, which is the pad (the gripper's material:
// stiffness, condim, torsional and rolling friction) or the table. An explicit pair replaces
// MuJoCo's dynamic contact of the same two geoms (no duplicate contacts).
void setObjectContactPairs(mjModel* m, const SceneInstance& inst, const SceneIds& ids) {
  for (int p = 0; p < m->npair; ++p) {
    const int other = m->pair_geom1[p], object_geom = m->pair_geom2[p];
    const auto it = std::find(ids.object_body.begin(), ids.object_body.end(), m->geom_bodyid[object_geom]);
    if (it == ids.object_body.end()) continue;  // a pair of the robot model's own
    const double mu = inst.objects[static_cast<std::size_t>(it - ids.object_body.begin())].friction;
    m->pair_dim[p] = std::max(m->geom_condim[other], m->geom_condim[object_geom]);
    for (int k = 0; k < mjNREF; ++k) m->pair_solref[mjNREF * p + k] = m->geom_solref[mjNREF * other + k];
    for (int k = 0; k < mjNIMP; ++k) m->pair_solimp[mjNIMP * p + k] = m->geom_solimp[mjNIMP * other + k];
    m->pair_margin[p] = std::max(m->geom_margin[other], m->geom_margin[object_geom]);
    m->pair_gap[p] = std::max(m->geom_gap[other], m->geom_gap[object_geom]);
    const mjtNum* f = m->geom_friction + 3 * other;  // slide, spin, roll
    const mjtNum friction[5] = {mu, mu, f[1], f[2], f[2]};
    std::copy(friction, friction + 5, m->pair_friction + 5 * p);
  }
}

// Looks names up and collects every problem, each at the YAML place of its name.
class NameResolver {
 public:
  NameResolver(const mjModel* m, const RobotSpec& robot) : m_(m), robot_(robot) {}

  // label: the key as the message names it, when it differs (a frame's 'tcp.body').
  int id(mjtObj type, const std::string& name, const std::string& key, const std::string& label = "") {
    const int id = mj_name2id(m_, type, name.c_str());
    if (id < 0) {
      const bool given = robot_.names.locs.count(key) != 0;
      const std::string& shown = label.empty() ? key : label;
      error(key, "the robot model (" + robot_.model + ") has no " + mju_type2Str(type) + " named '" + name + "' (" +
                     (given ? "'" + shown + "'" : "the default of '" + shown + "'; set it to the model's name") + ")");
    }
    return id;
  }
  void error(const std::string& key, const std::string& message) {
    errors_.push_back(robot_.locOf(key).str() + ": error: " + message);
  }
  void note(const std::string& key, const std::string& message) {
    notes_.push_back(robot_.locOf(key).str() + ": note: " + message);
  }
  void throwIfAny() const {
    if (errors_.empty()) return;
    std::string message;
    for (const std::string& e : errors_) message += (message.empty() ? "" : "\n") + e;
    throw SceneError(message);
  }
  std::vector<std::string> takeNotes() { return std::move(notes_); }

 private:
  const mjModel* m_;
  const RobotSpec& robot_;
  std::vector<std::string> errors_, notes_;
};

std::string indexed(const char* key, int i) { return std::string(key) + "[" + std::to_string(i) + "]"; }

// The arm's actuators must be torque motors on their joints, as the 1 kHz PD + gravity loop
// writes torques. A position or velocity servo is converted to a motor with its forcerange as
// ctrlrange, and a gear folded into the ctrlrange, each with a note; anything else is an error.
void checkArmActuator(mjModel* m, int a, int joint, const std::string& key, NameResolver& names) {
  const std::string name = mj_id2name(m, mjOBJ_ACTUATOR, a);
  const char* joint_name = mj_id2name(m, mjOBJ_JOINT, joint);
  if (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != joint) {
    names.error(key, "actuator '" + name + "' does not drive joint '" + joint_name + "' directly");
    return;
  }
  if (m->actuator_dyntype[a] != mjDYN_NONE || m->actuator_gaintype[a] != mjGAIN_FIXED) {
    names.error(key, "actuator '" + name + "' has activation dynamics or a non-constant gain; the arm's actuators must be torque motors (<motor>)");
    return;
  }
  mjtNum* gain = m->actuator_gainprm + mjNGAIN * a;
  mjtNum* bias = m->actuator_biasprm + mjNBIAS * a;
  mjtNum* range = m->actuator_ctrlrange + 2 * a;
  const bool servo = m->actuator_biastype[a] != mjBIAS_NONE;
  if (servo) {
    if (!m->actuator_forcelimited[a]) {
      names.error(key, "actuator '" + name + "' is a servo (position or velocity), not a torque motor, and has no forcerange "
                       "to take as the torque limit; make it <motor ctrlrange=\"-T T\"> or give it forcerange");
      return;
    }
    range[0] = m->actuator_forcerange[2 * a];
    range[1] = m->actuator_forcerange[2 * a + 1];
    m->actuator_ctrllimited[a] = 1;
    m->actuator_biastype[a] = mjBIAS_NONE;
    std::fill(bias, bias + mjNBIAS, 0.0);
    std::fill(gain, gain + mjNGAIN, 0.0);
    gain[0] = 1;
    names.note(key, "actuator '" + name + "' is a servo; graspsim drives the arm with torques, so it is used as a motor "
                    "with ctrlrange = its forcerange [" + shortNum(range[0]) + ", " + shortNum(range[1]) + "] N m");
  }
  if (!m->actuator_ctrllimited[a] || range[1] <= 0 || range[0] >= 0) {
    names.error(key, "actuator '" + name + "' has no torque limit: give it ctrllimited=\"true\" ctrlrange=\"-T T\"");
    return;
  }
  const double gear = m->actuator_gear[6 * a] * gain[0];
  if (gear != 1.0) {
    range[0] *= gear;
    range[1] *= gear;
    m->actuator_gear[6 * a] = 1;
    gain[0] = 1;
    names.note(key, "actuator '" + name + "' has a gear (times gain) of " + shortNum(gear) +
                    "; folded into its ctrlrange, which is now the joint torque");
  }
}

// Joint armature (reflected rotor inertia) keeps the stiff 1 kHz PD loop stable on light
// wrist links: an arm joint without any gets the bundled arm's 0.1 kg m^2, with a note.
constexpr double kDefaultArmature = 0.1;

bool checkArmJoint(mjModel* m, int joint, const std::string& key, NameResolver& names) {
  const std::string name = mj_id2name(m, mjOBJ_JOINT, joint);
  if (m->jnt_type[joint] != mjJNT_HINGE) {
    names.error(key, "joint '" + name + "' is not a hinge; the arm's joints are revolute");
    return false;
  }
  const int dof = m->jnt_dofadr[joint];
  if (m->dof_armature[dof] <= 0) {
    m->dof_armature[dof] = kDefaultArmature;
    names.note(key, "joint '" + name + "' has no armature; set to " + shortNum(kDefaultArmature) +
                    " kg m^2 (without it the torque loop is unstable on light links and grasps slip)");
  }
  return true;
}

// A finger's joint limits must hold against the grip force: with MuJoCo's default soft limit
// (solref 0.02, dmin 0.9) light fingers closed on nothing passed each other by 27 mm at 40 N and
// opened 13 mm past the stroke the planner assumes. These hold to 0.07 mm per finger at 100 N.
constexpr std::array<mjtNum, mjNREF> kFingerLimitSolref = {0.002, 1};
constexpr std::array<mjtNum, mjNIMP> kFingerLimitSolimp = {0.99, 0.999, 0.001, 0.5, 2};

void stiffenFingerLimit(mjModel* m, int joint, const std::string& key, NameResolver& names) {
  mjtNum* solref = m->jnt_solref + mjNREF * joint;
  mjtNum* solimp = m->jnt_solimp + mjNIMP * joint;
  if (std::equal(kFingerLimitSolref.begin(), kFingerLimitSolref.end(), solref) &&
      std::equal(kFingerLimitSolimp.begin(), kFingerLimitSolimp.end(), solimp)) {
    return;
  }
  std::copy(kFingerLimitSolref.begin(), kFingerLimitSolref.end(), solref);
  std::copy(kFingerLimitSolimp.begin(), kFingerLimitSolimp.end(), solimp);
  names.note(key, "finger joint '" + std::string(mj_id2name(m, mjOBJ_JOINT, joint)) +
                      "': its limit is made stiff (solreflimit 0.002 1, solimplimit 0.99 0.999 0.001), so that the "
                      "grip force cannot push the finger past its stroke");
}

SceneIds resolveIds(mjModel* m, const SceneInstance& inst, const RobotFile& robot_file,
                    std::vector<std::string>& notes) {
  const RobotSpec& robot = inst.scenario->robot;
  const RobotNames& n = robot.names;
  NameResolver names(m, robot);
  SceneIds ids;
  const int dof = static_cast<int>(n.joints.size());  // the scenario parser checked 6 or 7
  ids.arm_qpos.assign(dof, 0);
  ids.arm_dof.assign(dof, 0);
  ids.arm_actuator.assign(dof, 0);
  for (int i = 0; i < dof; ++i) {
    const std::string joint_key = indexed("robot.names.joints", i);
    int j = names.id(mjOBJ_JOINT, n.joints[i], joint_key);
    if (j >= 0 && !checkArmJoint(m, j, joint_key, names)) j = -1;
    if (j >= 0) {
      ids.arm_qpos[i] = m->jnt_qposadr[j];
      ids.arm_dof[i] = m->jnt_dofadr[j];
    }
    const std::string actuator_key = indexed("robot.names.actuators", i);
    ids.arm_actuator[i] = names.id(mjOBJ_ACTUATOR, n.actuators[i], actuator_key);
    if (j >= 0 && ids.arm_actuator[i] >= 0) checkArmActuator(m, ids.arm_actuator[i], j, actuator_key, names);
  }
  std::array<int, 2> finger{};
  for (int k = 0; k < 2; ++k) {
    const std::string key = indexed("robot.names.gripper.joints", k);
    finger[k] = names.id(mjOBJ_JOINT, n.finger_joints[k], key);
    if (finger[k] >= 0 && m->jnt_type[finger[k]] != mjJNT_SLIDE) {
      names.error(key, "finger joint '" + n.finger_joints[k] + "' is not a slide joint");
      finger[k] = -1;
    }
    if (finger[k] >= 0) stiffenFingerLimit(m, finger[k], key, names);
  }
  if (finger[0] >= 0 && finger[1] >= 0) {
    ids.finger_left_qpos = m->jnt_qposadr[finger[0]];
    ids.finger_right_qpos = m->jnt_qposadr[finger[1]];
    ids.finger_left_dof = m->jnt_dofadr[finger[0]];
    ids.finger_right_dof = m->jnt_dofadr[finger[1]];
  }
  ids.gripper_actuator = names.id(mjOBJ_ACTUATOR, n.gripper_actuator, "robot.names.gripper.actuator");
  // A frame given as a body has graspsim's site in it, unless the body does not exist.
  const auto frameSite = [&](const std::string& key, const RobotFrame& frame, const std::string& site) {
    if (frame.site.empty() && mj_name2id(m, mjOBJ_BODY, frame.body.c_str()) < 0) {
      return names.id(mjOBJ_BODY, frame.body, key, key + ".body");
    }
    return names.id(mjOBJ_SITE, site, key);
  };
  ids.tcp_site = frameSite("robot.names.tcp", n.tcp, robot_file.tcp_site);
  ids.flange_site = frameSite("robot.names.flange", n.flange, robot_file.flange_site);
  ids.base_body = names.id(mjOBJ_BODY, n.base, "robot.names.base");
  ids.gripper_body = names.id(mjOBJ_BODY, n.gripper_body, "robot.names.gripper.body");
  ids.finger_left_body = names.id(mjOBJ_BODY, n.finger_bodies[0], "robot.names.gripper.bodies[0]");
  ids.finger_right_body = names.id(mjOBJ_BODY, n.finger_bodies[1], "robot.names.gripper.bodies[1]");
  ids.pad_left_geom = names.id(mjOBJ_GEOM, n.pads[0], "robot.names.gripper.pads[0]");
  ids.pad_right_geom = names.id(mjOBJ_GEOM, n.pads[1], "robot.names.gripper.pads[1]");
  names.throwIfAny();
  notes = names.takeNotes();
  ids.table_geom = mj_name2id(m, mjOBJ_GEOM, kTableGeom);

  // The robot is included first, so its bodies are ids 1 .. (first object or end) - 1.
  ids.first_robot_body = ids.base_body;
  ids.last_robot_body = ids.base_body;
  for (int b = ids.base_body + 1; b < m->nbody; ++b) {
    int root = b;
    while (m->body_parentid[root] != 0) root = m->body_parentid[root];
    if (root != ids.base_body) break;
    ids.last_robot_body = b;
  }
  const auto sceneId = [m](mjtObj type, const std::string& name) {
    const int id = mj_name2id(m, type, name.c_str());
    if (id < 0) throw SceneError("internal: the scene has no " + std::string(mju_type2Str(type)) + " '" + name + "'");
    return id;
  };
  for (const ObjectInstance& o : inst.objects) {
    const int b = sceneId(mjOBJ_BODY, o.name);
    const int j = m->body_jntadr[b];
    ids.object_body.push_back(b);
    ids.object_geom.push_back(sceneId(mjOBJ_GEOM, o.name));
    ids.object_qpos.push_back(o.fixed ? -1 : m->jnt_qposadr[j]);
    ids.object_dof.push_back(o.fixed ? -1 : m->jnt_dofadr[j]);
  }
  for (const CameraInstance& c : inst.cameras) ids.camera.push_back(sceneId(mjOBJ_CAMERA, c.name));
  return ids;
}

}  // namespace

namespace {

// After MuJoCo's "repeated name in ... array" (which names neither the name nor the file): the
// object or camera whose name the robot model or the scene (the table and floor geoms) already
// uses, as the scenario's error at that name's YAML line; nullopt when it is none of them.
std::optional<std::string> nameClash(const SceneInstance& instance, const RobotFile& robot_file,
                                     const std::string& error) {
  if (error.find("repeated name") == std::string::npos) return std::nullopt;
  const Scenario& sc = *instance.scenario;
  std::string robot_error;
  mjModel* robot = compileRobotAlone(robot_file, robot_error);
  if (robot == nullptr) return std::nullopt;
  const auto names = [robot](std::initializer_list<std::pair<mjtObj, int>> types) {
    std::set<std::string> out;
    for (const auto& [type, count] : types) {
      for (int id = 0; id < count; ++id) {
        if (const char* name = mj_id2name(robot, type, id)) out.insert(name);
      }
    }
    return out;
  };
  std::set<std::string> taken =
      names({{mjOBJ_BODY, robot->nbody}, {mjOBJ_JOINT, robot->njnt}, {mjOBJ_GEOM, robot->ngeom}});
  const std::set<std::string> cameras = names({{mjOBJ_CAMERA, robot->ncam}});
  mj_deleteModel(robot);
  taken.insert({"table", "floor"});
  const std::string why = "' is also the name of a part of the robot model (" + sc.robot.model +
                          ") or of the scene (the table and floor); names must be unique in the compiled model";
  for (const ObjectInstance& o : instance.objects) {
    if (taken.count(o.name) && o.spec >= 0 && o.spec < static_cast<int>(sc.objects.size())) {
      return sc.objects[static_cast<std::size_t>(o.spec)].loc.str() + ": error: object name '" + o.name + why;
    }
  }
  for (const CameraSpec& c : sc.cameras) {
    if (cameras.count(c.name)) return c.loc.str() + ": error: camera name '" + c.name + why;
  }
  return std::nullopt;
}

}  // namespace

std::shared_ptr<const Scene> Scene::compile(const SceneInstance& instance) {
  if (instance.scenario == nullptr) throw SceneError("scene instance has no scenario");
  std::shared_ptr<Scene> scene(new Scene());
  scene->instance_ = instance;

  // The generated file and the prepared robot live in a VFS (robot_files/robot_file.h).
  const RobotFile robot_file = [&] {
    try {
      return prepareRobotFile(instance.scenario->robot);
    } catch (const robot_files::RobotFileError& e) {
      throw SceneError(e.what());  // the scene's callers see one error type, with the file's lines
    }
  }();
  scene->xml_ = composeXml(instance, robot_file);
  std::string error;
  scene->model_ = compileScene(robot_file, scene->xml_, error);
  if (scene->model_ == nullptr) {
    if (const std::optional<std::string> clash = nameClash(instance, robot_file, error)) throw SceneError(*clash);
    throw SceneError(instance.scenario->file + ": error: the scene does not compile (robot model " +
                     instance.scenario->robot.model + "): " + error);
  }
  mjModel* m = scene->model_;
  scene->notes_ = robot_file.notes;
  std::vector<std::string> name_notes;
  scene->ids_ = resolveIds(m, instance, robot_file, name_notes);
  scene->notes_.insert(scene->notes_.end(), name_notes.begin(), name_notes.end());
  setObjectContactPairs(m, instance, scene->ids_);

  // Base pose from the scenario; then recompute the constants that depend on it.
  const RobotSpec& robot = instance.scenario->robot;
  const int base = scene->ids_.base_body;
  for (int k = 0; k < 3; ++k) m->body_pos[3 * base + k] = robot.base_position[k];
  const double half_yaw = robot.base_yaw_deg * std::numbers::pi / 360.0;
  m->body_quat[4 * base + 0] = std::cos(half_yaw);
  m->body_quat[4 * base + 1] = 0;
  m->body_quat[4 * base + 2] = 0;
  m->body_quat[4 * base + 3] = std::sin(half_yaw);
  mjData* d = mj_makeData(m);
  mj_setConst(m, d);
  mj_deleteData(d);
  return scene;
}

Scene::~Scene() {
  if (model_ != nullptr) mj_deleteModel(model_);
}

ArmVector Scene::armLowerLimits() const {
  ArmVector v(armDof());
  for (int i = 0; i < armDof(); ++i) v[i] = model_->jnt_range[2 * model_->dof_jntid[ids_.arm_dof[i]]];
  return v;
}

ArmVector Scene::armUpperLimits() const {
  ArmVector v(armDof());
  for (int i = 0; i < armDof(); ++i) {
    v[i] = model_->jnt_range[2 * model_->dof_jntid[ids_.arm_dof[i]] + 1];
  }
  return v;
}

ArmVector Scene::armTorqueLimits() const {
  ArmVector v(armDof());
  for (int i = 0; i < armDof(); ++i) v[i] = model_->actuator_ctrlrange[2 * ids_.arm_actuator[i] + 1];
  return v;
}

double Scene::maxGripperWidth() const {
  const mjModel* m = model_;
  return m->jnt_range[2 * m->dof_jntid[ids_.finger_left_dof] + 1] +
         m->jnt_range[2 * m->dof_jntid[ids_.finger_right_dof] + 1];
}

World::World(std::shared_ptr<const Scene> scene) : scene_(std::move(scene)) {
  // qpos0 is MuJoCo's reference configuration (hinge angles are measured from it), so the home
  // pose is set here rather than in the model. Objects start at their sampled poses (qpos0).
  const mjModel* m = scene_->model();
  data_ = mj_makeData(m);
  const SceneIds& ids = scene_->ids();
  const auto& home = scene_->instance().scenario->robot.home;
  for (int i = 0; i < scene_->armDof(); ++i) data_->qpos[ids.arm_qpos[i]] = home[i];
  const double open = 0.5 * scene_->maxGripperWidth();
  data_->qpos[ids.finger_left_qpos] = open;
  data_->qpos[ids.finger_right_qpos] = open;
  mj_forward(m, data_);
}

World::~World() { mj_deleteData(data_); }

ArmVector World::armQ() const {
  ArmVector q(scene_->armDof());
  for (int i = 0; i < q.size(); ++i) q[i] = data_->qpos[scene_->ids().arm_qpos[i]];
  return q;
}

ArmVector World::armQd() const {
  ArmVector qd(scene_->armDof());
  for (int i = 0; i < qd.size(); ++i) qd[i] = data_->qvel[scene_->ids().arm_dof[i]];
  return qd;
}

void World::setArmQ(const ArmVector& q) {
  if (q.size() != scene_->armDof()) {
    throw std::logic_error("World::setArmQ: " + std::to_string(q.size()) + " joint values for an arm of " +
                           std::to_string(scene_->armDof()));
  }
  for (int i = 0; i < q.size(); ++i) {
    data_->qpos[scene_->ids().arm_qpos[i]] = q[i];
    data_->qvel[scene_->ids().arm_dof[i]] = 0;
  }
}

double World::gripperWidth() const {
  const SceneIds& ids = scene_->ids();
  return data_->qpos[ids.finger_left_qpos] + data_->qpos[ids.finger_right_qpos];
}

Eigen::Isometry3d sitePose(const mjModel*, const mjData* d, int site) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
  X.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site);
  return X;
}

Eigen::Isometry3d World::tcpPose() const { return sitePose(model(), data_, scene_->ids().tcp_site); }

Eigen::Isometry3d World::objectPose(int object) const {
  const int b = scene_->ids().object_body[object];
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * b);
  X.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->xmat + 9 * b);
  return X;
}

void World::forward() { mj_forward(model(), data_); }

}  // namespace graspsim::sim
