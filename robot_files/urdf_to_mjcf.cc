#include "robot_files/urdf_to_mjcf.h"

#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "common/mjcf_text.h"
#include "robot_files/urdf_lint.h"

namespace graspsim::robot_files {

using scenario::RobotNames;
using scenario::RobotSpec;
namespace {

using common::mjcf::num;
using common::mjcf::shortNum;
using common::mjcf::attr;

namespace fs = std::filesystem;

constexpr double kHingeArmature = 0.1;   // kg m^2, the bundled arm's
constexpr double kSlideArmature = 0.01;  // kg, the bundled fingers'
constexpr double kFingerDamping = 100;   // N s/m, the bundled fingers'
constexpr double kGripperForce = 100;    // N, the gripper motor's limit (the scenario's forces are below)

std::string posQuat(const urdf::Pose& pose) {
  const urdf::Vector3& p = pose.position;
  const urdf::Rotation& q = pose.rotation;
  return "pos=\"" + num(p.x) + " " + num(p.y) + " " + num(p.z) + "\" quat=\"" + num(q.w) + " " + num(q.x) + " " +
         num(q.y) + " " + num(q.z) + "\"";
}

class Converter {
 public:
  Converter(const RobotSpec& robot, const urdf::ModelInterface& model, std::vector<std::string>& notes)
      : robot_(robot), model_(model), notes_(notes) {
    const RobotNames& n = robot.names;
    fingers_.insert(n.finger_joints.begin(), n.finger_joints.end());
    pads_.insert(n.pads.begin(), n.pads.end());
  }

  std::string convert() {
    std::ostringstream bodies;
    body(*model_.getRoot(), nullptr, bodies, 2);
    if (!errors_.empty()) {
      std::string message;
      for (const std::string& e : errors_) message += (message.empty() ? "" : "\n") + e;
      throw RobotFileError(message);
    }
    std::ostringstream x;
    x << "<mujoco model=\"" << attr(model_.getName()) << "\">\n"
      << "  <!-- Converted from " << attr(robot_.model) << " by graspsim (robot_files/urdf_to_mjcf). -->\n"
      << "  <compiler angle=\"radian\"/>\n";
    if (!assets_.str().empty()) x << "  <asset>\n" << assets_.str() << "  </asset>\n";
    x << "  <worldbody>\n" << bodies.str() << "  </worldbody>\n";
    const std::array<std::string, 2>& fingers = robot_.names.finger_joints;
    const bool gripper = std::all_of(fingers.begin(), fingers.end(), [this](const std::string& f) { return slides_.count(f); });
    if (gripper) {
      // graspsim's gripper drive (models/ur5e_gripper.xml): the opening is the fingers' sum.
      x << "  <tendon>\n    <fixed name=\"graspsim_gripper_width\">\n";
      for (const std::string& f : fingers) x << "      <joint joint=\"" << attr(f) << "\" coef=\"1\"/>\n";
      x << "    </fixed>\n  </tendon>\n"
        << "  <equality>\n    <joint joint1=\"" << attr(fingers[1]) << "\" joint2=\"" << attr(fingers[0])
        << "\" polycoef=\"0 1 0 0 0\" solref=\"0.005 1\"/>\n  </equality>\n";
    }
    x << "  <actuator>\n" << motors_.str();
    if (gripper) {
      x << "    <motor name=\"" << attr(robot_.names.gripper_actuator) << "\" tendon=\"graspsim_gripper_width\" "
        << "ctrllimited=\"true\" ctrlrange=\"" << num(-kGripperForce) << " " << num(kGripperForce) << "\"/>\n";
    }
    x << "  </actuator>\n</mujoco>\n";
    return x.str();
  }

 private:
  void error(const std::string& m) { errors_.push_back(robot_.model + ": error: " + m); }
  void note(const std::string& m) { notes_.push_back(robot_.model + ": note: " + m); }

  void body(const urdf::Link& link, const urdf::Joint* parent, std::ostringstream& x, int depth) {
    const std::string pad(static_cast<size_t>(2 * depth), ' ');
    x << pad << "<body name=\"" << attr(link.name) << "\"";
    if (parent != nullptr) x << " " << posQuat(parent->parent_to_joint_origin_transform);
    x << ">\n";
    if (parent != nullptr) joint(*parent, x, pad + "  ");
    if (link.inertial != nullptr && link.inertial->mass > 0) inertial(*link.inertial, x, pad + "  ");
    // What the camera sees is the visual geometry when the link has some, else the collision.
    const bool has_visual = std::any_of(link.visual_array.begin(), link.visual_array.end(),
                                        [](const urdf::VisualSharedPtr& v) { return v != nullptr && v->geometry != nullptr; });
    int unnamed = 0;
    for (const urdf::CollisionSharedPtr& c : link.collision_array) {
      if (c == nullptr || c->geometry == nullptr) continue;
      const std::string name = !c->name.empty() ? c->name : link.name + "_collision_" + std::to_string(unnamed++);
      geom(*c, name, has_visual, x, pad + "  ");
    }
    int visuals = 0;
    for (const urdf::VisualSharedPtr& v : link.visual_array) {
      if (v == nullptr || v->geometry == nullptr) continue;
      visual(*v, link.name + "_visual_" + std::to_string(visuals++), x, pad + "  ");
    }
    for (const urdf::JointSharedPtr& j : link.child_joints) {
      const urdf::LinkConstSharedPtr child = model_.getLink(j->child_link_name);
      if (child != nullptr) body(*child, j.get(), x, depth + 1);
    }
    x << pad << "</body>\n";
  }

  void joint(const urdf::Joint& j, std::ostringstream& x, const std::string& pad) {
    if (j.type == urdf::Joint::FIXED) return;
    if (j.type == urdf::Joint::FLOATING || j.type == urdf::Joint::PLANAR) {
      error("joint '" + j.name + "' is floating or planar; graspsim's robots are fixed-base serial chains");
      return;
    }
    const bool slide = j.type == urdf::Joint::PRISMATIC;
    const bool finger = fingers_.count(j.name) != 0;
    const double damping = j.dynamics != nullptr ? j.dynamics->damping : 0.0;
    const double used_damping = finger && damping <= 0 ? kFingerDamping : damping;
    const double armature = slide ? kSlideArmature : kHingeArmature;
    x << pad << "<joint name=\"" << attr(j.name) << "\" type=\"" << (slide ? "slide" : "hinge") << "\" axis=\""
      << num(j.axis.x) << " " << num(j.axis.y) << " " << num(j.axis.z) << "\"";
    if (j.type != urdf::Joint::CONTINUOUS && j.limits != nullptr) {
      x << " limited=\"true\" range=\"" << num(j.limits->lower) << " " << num(j.limits->upper) << "\"";
    } else {
      x << " limited=\"false\"";
    }
    x << " armature=\"" << num(armature) << "\" damping=\"" << num(used_damping) << "\"/>\n";
    note("joint '" + j.name + "': armature " + shortNum(armature) + (slide ? " kg" : " kg m^2") +
         " (URDF has none), damping " + shortNum(used_damping) +
         (finger && damping <= 0 ? " (graspsim's finger damping)" : damping > 0 ? " (its <dynamics>)" : " (none given)"));
    if (slide) slides_.insert(j.name);
    if (finger) return;  // driven by the gripper's tendon motor
    const double effort = j.limits != nullptr ? j.limits->effort : 0.0;
    motors_ << "    <motor name=\"" << attr(j.name) << "\" joint=\"" << attr(j.name) << "\" ctrllimited=\"true\" ctrlrange=\""
            << num(-effort) << " " << num(effort) << "\"/>\n";
  }

  // URDF's inertia is about the centre of mass in the inertial frame; MJCF's fullinertia is in
  // the body frame's orientation, so the tensor is rotated: I_body = R I R^T.
  void inertial(const urdf::Inertial& in, std::ostringstream& x, const std::string& pad) {
    const urdf::Rotation& r = in.origin.rotation;
    const Eigen::Matrix3d R = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Matrix3d B = R * I * R.transpose();
    const urdf::Vector3& p = in.origin.position;
    x << pad << "<inertial pos=\"" << num(p.x) << " " << num(p.y) << " " << num(p.z) << "\" mass=\"" << num(in.mass)
      << "\" fullinertia=\"" << num(B(0, 0)) << " " << num(B(1, 1)) << " " << num(B(2, 2)) << " " << num(B(0, 1)) << " "
      << num(B(0, 2)) << " " << num(B(1, 2)) << "\"/>\n";
  }

  // The MJCF type and size of a URDF geometry; "" after an error.
  std::string shapeOf(const urdf::Geometry& g) {
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(g);
        return "type=\"box\" size=\"" + num(b.dim.x / 2) + " " + num(b.dim.y / 2) + " " + num(b.dim.z / 2) + "\"";
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cy = static_cast<const urdf::Cylinder&>(g);
        return "type=\"cylinder\" size=\"" + num(cy.radius) + " " + num(cy.length / 2) + "\"";
      }
      case urdf::Geometry::SPHERE:
        return "type=\"sphere\" size=\"" + num(static_cast<const urdf::Sphere&>(g).radius) + "\"";
      case urdf::Geometry::MESH: {
        const std::string mesh = meshAsset(static_cast<const urdf::Mesh&>(g));
        return mesh.empty() ? "" : "type=\"mesh\" mesh=\"" + attr(mesh) + "\"";
      }
    }
    return "";
  }

  // A collision geom collides and, when its link has visual geometry, is not drawn (group 3).
  void geom(const urdf::Collision& c, const std::string& name, bool hidden, std::ostringstream& x,
            const std::string& pad) {
    const std::string shape = shapeOf(*c.geometry);
    if (shape.empty()) return;
    x << pad << "<geom name=\"" << attr(name) << "\" " << shape << " " << posQuat(c.origin)
      << " contype=\"1\" conaffinity=\"1\" group=\"" << (hidden ? 3 : 0) << "\"";
    if (pads_.count(name)) {
      // The bundled pads' material (models/ur5e_gripper.xml, class pad).
      x << " condim=\"4\" friction=\"1.0 0.01 0.001\" solref=\"0.002 1\" solimp=\"0.95 0.99 0.001\" priority=\"1\"";
    } else {
      x << " condim=\"3\" friction=\"0.8 0.005 0.0001\"";
    }
    x << "/>\n";
  }

  // A visual geom is drawn (group 1) and touches nothing; it has no mass (the link's inertial,
  // or its collision geoms, have it).
  void visual(const urdf::Visual& v, const std::string& name, std::ostringstream& x, const std::string& pad) {
    const std::string shape = shapeOf(*v.geometry);
    if (shape.empty()) return;
    x << pad << "<geom name=\"" << attr(name) << "\" " << shape << " " << posQuat(v.origin)
      << " contype=\"0\" conaffinity=\"0\" group=\"1\" density=\"0\"";
    if (v.material != nullptr) {
      const urdf::Color& c = v.material->color;
      x << " rgba=\"" << num(c.r) << " " << num(c.g) << " " << num(c.b) << " " << num(c.a) << "\"";
    }
    x << "/>\n";
  }

  // The asset name of a mesh file (one asset per file and scale); "" after an error.
  std::string meshAsset(const urdf::Mesh& mesh) {
    const std::optional<fs::path> path = urdfResourcePath(mesh.filename, robot_.model, robot_.packages);
    if (!path) {
      error("mesh '" + mesh.filename + "': no folder for its package; give it in robot.packages");
      return "";
    }
    // (A format MuJoCo 2.2 cannot read is given to it inline by prepareRobotFile.)
    const std::string key = path->lexically_normal().string() + " " + num(mesh.scale.x) + " " + num(mesh.scale.y) + " " +
                            num(mesh.scale.z);
    auto it = meshes_.find(key);
    if (it == meshes_.end()) {
      std::string name = "mesh_";  // (not "mesh_" + ...: GCC 12's false -Wrestrict)
      name += std::to_string(meshes_.size());
      it = meshes_.emplace(key, name).first;
      assets_ << "    <mesh name=\"" << name << "\" file=\"" << attr(path->lexically_normal().string()) << "\" scale=\""
              << num(mesh.scale.x) << " " << num(mesh.scale.y) << " " << num(mesh.scale.z) << "\"/>\n";
    }
    return it->second;
  }

  const RobotSpec& robot_;
  const urdf::ModelInterface& model_;
  std::vector<std::string>& notes_;
  std::vector<std::string> errors_;
  std::set<std::string> fingers_, pads_, slides_;
  std::map<std::string, std::string> meshes_;  // file + scale -> asset name
  std::ostringstream assets_, motors_;
};

}  // namespace

std::string urdfToMjcf(const RobotSpec& robot, std::vector<std::string>& notes) {
  LintOptions options;
  options.packages = robot.packages;
  options.compare_geometry = false;  // a warning only, and reading every mesh costs each episode
  const LintReport lint = lintUrdf(robot.model, options);
  std::string errors;
  for (const LintFinding& f : lint.findings) {
    if (f.severity == LintFinding::Severity::kError) {
      if (!errors.empty()) errors += '\n';
      errors += f.str();
    } else {
      notes.push_back(f.str());
    }
  }
  if (!errors.empty()) throw RobotFileError(errors);
  std::ifstream in(robot.model, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  if (model == nullptr || model->getRoot() == nullptr) {
    throw RobotFileError(robot.model + ": error: urdfdom does not read this URDF");
  }
  return Converter(robot, *model, notes).convert();
}

}  // namespace graspsim::robot_files
