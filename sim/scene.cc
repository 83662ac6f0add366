#include "sim/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <set>
#include <sstream>

namespace graspsim::sim {
namespace {

constexpr const char* kPadLeftGeom = "finger_left_pad";
constexpr const char* kPadRightGeom = "finger_right_pad";
constexpr const char* kTableGeom = "table";

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string quat(const Eigen::Quaterniond& q) {
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

std::string rgba(const std::array<float, 4>& c) {
  return num(c[0]) + " " + num(c[1]) + " " + num(c[2]) + " " + num(c[3]);
}

// Text for a double-quoted XML attribute. Names are validated identifiers already; paths are not.
std::string attr(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out.push_back(c);
    }
  }
  return out;
}

// The parts of the scene that are not the robot: options, lights, table, objects, cameras.
std::string composeXml(const SceneInstance& inst) {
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
    << "  <include file=\"" << attr(sc.robot.model) << "\"/>\n"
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

  for (const ObjectInstance& o : inst.objects) {
    const Eigen::Quaterniond q(o.X_WO.rotation());
    x << "    <body name=\"" << attr(o.name) << "\" pos=\"" << vec(o.X_WO.translation()) << "\" quat=\""
      << quat(q) << "\">\n";
    if (!o.fixed) x << "      <freejoint name=\"" << attr(o.name) << "\"/>\n";
    x << "      <geom name=\"" << attr(o.name) << "\" ";
    if (o.shape == ShapeKind::kCylinder) {
      x << "type=\"cylinder\" size=\"" << num(o.radius) << " " << num(o.height / 2) << "\"";
    } else {
      x << "type=\"box\" size=\"" << num(o.size.x() / 2) << " " << num(o.size.y() / 2) << " "
        << num(o.size.z() / 2) << "\"";
    }
    x << " mass=\"" << num(o.mass) << "\" condim=\"4\" friction=\"" << num(o.friction)
      << " 0.01 0.001\" rgba=\"" << rgba(o.rgba) << "\"/>\n"
      << "    </body>\n";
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
    for (const char* other : {kPadLeftGeom, kPadRightGeom, kTableGeom}) {
      x << "    <pair geom1=\"" << other << "\" geom2=\"" << attr(o.name) << "\"/>\n";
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
    const auto it = std::find(ids.object_geom.begin(), ids.object_geom.end(), object_geom);
    if (it == ids.object_geom.end()) continue;  // a pair of the robot model's own
    const double mu = inst.objects[static_cast<std::size_t>(it - ids.object_geom.begin())].friction;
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

int requireId(const mjModel* m, mjtObj type, const std::string& name, const std::string& model_file) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    throw SceneError(model_file + ": error: the robot model has no " + mju_type2Str(type) +
                     " named '" + name + "'");
  }
  return id;
}

SceneIds resolveIds(const mjModel* m, const SceneInstance& inst) {
  const std::string& file = inst.scenario->robot.model;
  SceneIds ids;
  static constexpr std::array<const char*, kArmDof> kJoints = {
      "shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
      "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  static constexpr std::array<const char*, kArmDof> kActuators = {
      "shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"};
  for (int i = 0; i < kArmDof; ++i) {
    const int j = requireId(m, mjOBJ_JOINT, kJoints[i], file);
    ids.arm_qpos[i] = m->jnt_qposadr[j];
    ids.arm_dof[i] = m->jnt_dofadr[j];
    ids.arm_actuator[i] = requireId(m, mjOBJ_ACTUATOR, kActuators[i], file);
  }
  const int fl = requireId(m, mjOBJ_JOINT, "finger_left_joint", file);
  const int fr = requireId(m, mjOBJ_JOINT, "finger_right_joint", file);
  ids.finger_left_qpos = m->jnt_qposadr[fl];
  ids.finger_right_qpos = m->jnt_qposadr[fr];
  ids.finger_left_dof = m->jnt_dofadr[fl];
  ids.finger_right_dof = m->jnt_dofadr[fr];
  ids.gripper_actuator = requireId(m, mjOBJ_ACTUATOR, "gripper", file);
  ids.tcp_site = requireId(m, mjOBJ_SITE, "tcp", file);
  ids.flange_site = requireId(m, mjOBJ_SITE, "flange", file);
  ids.base_body = requireId(m, mjOBJ_BODY, "base_link", file);
  ids.gripper_body = requireId(m, mjOBJ_BODY, "gripper_base", file);
  ids.finger_left_body = requireId(m, mjOBJ_BODY, "finger_left", file);
  ids.finger_right_body = requireId(m, mjOBJ_BODY, "finger_right", file);
  ids.pad_left_geom = requireId(m, mjOBJ_GEOM, kPadLeftGeom, file);
  ids.pad_right_geom = requireId(m, mjOBJ_GEOM, kPadRightGeom, file);
  ids.table_geom = requireId(m, mjOBJ_GEOM, kTableGeom, file);

  // The robot is included first, so its bodies are ids 1 .. (first object or end) - 1.
  ids.first_robot_body = ids.base_body;
  ids.last_robot_body = ids.base_body;
  for (int b = ids.base_body + 1; b < m->nbody; ++b) {
    int root = b;
    while (m->body_parentid[root] != 0) root = m->body_parentid[root];
    if (root != ids.base_body) break;
    ids.last_robot_body = b;
  }
  for (const ObjectInstance& o : inst.objects) {
    const int b = requireId(m, mjOBJ_BODY, o.name, file);
    const int j = m->body_jntadr[b];
    ids.object_body.push_back(b);
    ids.object_geom.push_back(requireId(m, mjOBJ_GEOM, o.name, file));
    ids.object_qpos.push_back(o.fixed ? -1 : m->jnt_qposadr[j]);
    ids.object_dof.push_back(o.fixed ? -1 : m->jnt_dofadr[j]);
  }
  for (const CameraInstance& c : inst.cameras) {
    ids.camera.push_back(requireId(m, mjOBJ_CAMERA, c.name, file));
  }
  return ids;
}

}  // namespace

namespace {

// After MuJoCo's "repeated name in ... array" (which names neither the name nor the file): the
// object or camera whose name the robot model or the scene (the table and floor geoms) already
// uses, as the scenario's error at that name's YAML line; nullopt when it is none of them.
std::optional<std::string> nameClash(const SceneInstance& instance, const std::string& error) {
  if (error.find("repeated name") == std::string::npos) return std::nullopt;
  const Scenario& sc = *instance.scenario;
  char robot_error[1024] = "";
  mjModel* robot = mj_loadXML(sc.robot.model.c_str(), nullptr, robot_error, sizeof robot_error);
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
  scene->xml_ = composeXml(instance);

  // The generated file lives in a VFS; the robot MJCF is included by its absolute path.
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* kName = "graspsim_scene.xml";
  if (mj_makeEmptyFileVFS(&vfs, kName, static_cast<int>(scene->xml_.size())) != 0) {
    throw SceneError("cannot create the MuJoCo virtual file for the scene");
  }
  std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, kName)], scene->xml_.data(), scene->xml_.size());
  char error[1024] = "";
  scene->model_ = mj_loadXML(kName, &vfs, error, sizeof error);
  mj_deleteVFS(&vfs);
  if (scene->model_ == nullptr) {
    if (const std::optional<std::string> clash = nameClash(instance, error)) throw SceneError(*clash);
    throw SceneError(instance.scenario->file + ": error: the scene does not compile (robot model " +
                     instance.scenario->robot.model + "): " + error);
  }
  mjModel* m = scene->model_;
  scene->ids_ = resolveIds(m, instance);
  setObjectContactPairs(m, instance, scene->ids_);

  // Base pose from the scenario; then recompute the constants that depend on it.
  const RobotSpec& robot = instance.scenario->robot;
  const int base = scene->ids_.base_body;
  for (int k = 0; k < 3; ++k) m->body_pos[3 * base + k] = robot.base_position[k];
  const double half_yaw = robot.base_yaw_deg * M_PI / 360.0;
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
  ArmVector v;
  for (int i = 0; i < kArmDof; ++i) v[i] = model_->jnt_range[2 * model_->dof_jntid[ids_.arm_dof[i]]];
  return v;
}

ArmVector Scene::armUpperLimits() const {
  ArmVector v;
  for (int i = 0; i < kArmDof; ++i) {
    v[i] = model_->jnt_range[2 * model_->dof_jntid[ids_.arm_dof[i]] + 1];
  }
  return v;
}

ArmVector Scene::armTorqueLimits() const {
  ArmVector v;
  for (int i = 0; i < kArmDof; ++i) v[i] = model_->actuator_ctrlrange[2 * ids_.arm_actuator[i] + 1];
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
  for (int i = 0; i < kArmDof; ++i) data_->qpos[ids.arm_qpos[i]] = home[i];
  const double open = 0.5 * scene_->maxGripperWidth();
  data_->qpos[ids.finger_left_qpos] = open;
  data_->qpos[ids.finger_right_qpos] = open;
  mj_forward(m, data_);
}

World::~World() { mj_deleteData(data_); }

ArmVector World::armQ() const {
  ArmVector q;
  for (int i = 0; i < kArmDof; ++i) q[i] = data_->qpos[scene_->ids().arm_qpos[i]];
  return q;
}

ArmVector World::armQd() const {
  ArmVector qd;
  for (int i = 0; i < kArmDof; ++i) qd[i] = data_->qvel[scene_->ids().arm_dof[i]];
  return qd;
}

void World::setArmQ(const ArmVector& q) {
  for (int i = 0; i < kArmDof; ++i) {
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
