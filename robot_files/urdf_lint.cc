#include "robot_files/urdf_lint.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Dense>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <tinyxml2.h>


namespace graspsim::robot_files {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

constexpr std::uintmax_t kMaxFileBytes = 64u << 20;

// The attributes URDF defines, per element (ROS's urdfdom and the URDF XML specification).
// Elements not listed (gazebo, transmission, ros2_control, mujoco, ...) are extensions and are
// not checked.
const std::map<std::string, std::set<std::string>>& urdfAttributes() {
  static const std::map<std::string, std::set<std::string>> k = {
      {"robot", {"name", "version", "xmlns:xacro"}},
      {"link", {"name", "type"}},
      {"joint", {"name", "type"}},
      {"origin", {"xyz", "rpy"}},
      {"parent", {"link"}},
      {"child", {"link"}},
      {"axis", {"xyz"}},
      {"limit", {"lower", "upper", "effort", "velocity"}},
      {"dynamics", {"damping", "friction"}},
      {"mimic", {"joint", "multiplier", "offset"}},
      {"safety_controller", {"soft_lower_limit", "soft_upper_limit", "k_position", "k_velocity"}},
      {"calibration", {"rising", "falling", "reference_position"}},
      {"inertial", {}},
      {"mass", {"value"}},
      {"inertia", {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}},
      {"visual", {"name"}},
      {"collision", {"name"}},
      {"geometry", {}},
      {"box", {"size"}},
      {"cylinder", {"radius", "length"}},
      {"sphere", {"radius"}},
      {"mesh", {"filename", "scale"}},
      {"material", {"name"}},
      {"color", {"rgba"}},
      {"texture", {"filename"}},
  };
  return k;
}

class Linter {
 public:
  Linter(std::string file, const LintOptions& options) : file_(std::move(file)), options_(options) {}

  void error(const XMLElement* e, const std::string& m) { add(LintFinding::Severity::kError, e, m); }
  void warning(const XMLElement* e, const std::string& m) { add(LintFinding::Severity::kWarning, e, m); }
  std::vector<LintFinding> take() { return std::move(findings_); }

  // Numbers of an attribute ("0 0 1"): nullopt, with an error, if it is not count finite numbers.
  std::optional<std::vector<double>> numbers(const XMLElement* e, const char* attribute, size_t count) {
    const char* text = e->Attribute(attribute);
    if (text == nullptr) return std::nullopt;
    std::istringstream in(text);
    std::vector<double> v;
    double x = 0;
    while (in >> x) v.push_back(x);
    if (!in.eof() || v.size() != count || !std::all_of(v.begin(), v.end(), [](double d) { return std::isfinite(d); })) {
      error(e, "attribute '" + std::string(attribute) + "' of <" + e->Name() + "> must be " + std::to_string(count) +
                   " finite number" + (count > 1 ? "s" : "") + ", got '" + text + "'");
      return std::nullopt;
    }
    return v;
  }
  std::optional<double> number(const XMLElement* e, const char* attribute) {
    const auto v = numbers(e, attribute, 1);
    return v ? std::optional<double>((*v)[0]) : std::nullopt;
  }

  void checkAttributes(const XMLElement* e) {
    for (; e != nullptr; e = e->NextSiblingElement()) {
      const auto known = urdfAttributes().find(e->Name());
      if (known == urdfAttributes().end()) continue;  // an extension: not ours to judge
      for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
        if (known->second.count(a->Name()) == 0) {
          warning(e, "attribute '" + std::string(a->Name()) + "' of <" + e->Name() + "> is not URDF; it is ignored");
        }
      }
      checkAttributes(e->FirstChildElement());
    }
  }

  std::optional<fs::path> meshPath(const std::string& name) const {
    return urdfResourcePath(name, file_, options_.packages);
  }

  const LintOptions& options() const { return options_; }

 private:
  void add(LintFinding::Severity s, const XMLElement* e, const std::string& m) {
    findings_.push_back({s, file_, e != nullptr ? e->GetLineNum() : 0, m});
  }
  std::string file_;
  const LintOptions& options_;
  std::vector<LintFinding> findings_;
};

// ---- geometry ---------------------------------------------------------------------------------

// The axis-aligned extents (in the geometry's own frame) of a <geometry>, or nullopt.
std::optional<Eigen::Vector3d> extents(const XMLElement* geometry, Linter& lint, bool report_missing_mesh) {
  if (geometry == nullptr) return std::nullopt;
  if (const XMLElement* box = geometry->FirstChildElement("box")) {
    const auto size = lint.numbers(box, "size", 3);
    return size ? std::optional<Eigen::Vector3d>(Eigen::Vector3d((*size)[0], (*size)[1], (*size)[2])) : std::nullopt;
  }
  if (const XMLElement* c = geometry->FirstChildElement("cylinder")) {
    const auto r = lint.number(c, "radius"), l = lint.number(c, "length");
    if (!r || !l) return std::nullopt;
    return Eigen::Vector3d(2 * *r, 2 * *r, *l);
  }
  if (const XMLElement* s = geometry->FirstChildElement("sphere")) {
    const auto r = lint.number(s, "radius");
    return r ? std::optional<Eigen::Vector3d>(Eigen::Vector3d::Constant(2 * *r)) : std::nullopt;
  }
  const XMLElement* mesh = geometry->FirstChildElement("mesh");
  if (mesh == nullptr) return std::nullopt;
  const char* name = mesh->Attribute("filename");
  if (name == nullptr) {
    lint.error(mesh, "<mesh> without a filename");
    return std::nullopt;
  }
  const std::optional<fs::path> path = lint.meshPath(name);
  std::error_code ec;
  if (!path || !fs::is_regular_file(*path, ec)) {
    if (report_missing_mesh) {
      lint.error(mesh, "mesh file '" + std::string(name) + "' not found" +
                           (path ? " (looked for " + path->string() + ")" : " (no folder for its package)"));
    }
    return std::nullopt;
  }
  if (fs::file_size(*path, ec) > kMaxFileBytes) {
    lint.error(mesh, "mesh file '" + path->string() + "' is larger than 64 MiB");
    return std::nullopt;
  }
  if (!lint.options().compare_geometry) return std::nullopt;
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path->string(), aiProcess_Triangulate);
  if (scene == nullptr || scene->mNumMeshes == 0) {
    lint.error(mesh, "mesh file '" + path->string() + "' cannot be read: " + importer.GetErrorString());
    return std::nullopt;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    for (unsigned v = 0; v < scene->mMeshes[m]->mNumVertices; ++v) {
      const aiVector3D& p = scene->mMeshes[m]->mVertices[v];
      lo = lo.cwiseMin(Eigen::Vector3d(p.x, p.y, p.z));
      hi = hi.cwiseMax(Eigen::Vector3d(p.x, p.y, p.z));
    }
  }
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  if (const auto s = lint.numbers(mesh, "scale", 3)) scale = Eigen::Vector3d((*s)[0], (*s)[1], (*s)[2]);
  return ((hi - lo).array() * scale.array().abs()).matrix();
}

std::string size3(const Eigen::Vector3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.3g x %.3g x %.3g m", v.x(), v.y(), v.z());
  return buf;
}

void checkGeometry(const XMLElement* link, const std::string& name, Linter& lint) {
  // Every mesh file must exist; the first visual and collision are compared.
  for (const char* kind : {"visual", "collision"}) {
    for (const XMLElement* e = link->FirstChildElement(kind); e != nullptr; e = e->NextSiblingElement(kind)) {
      if (e != link->FirstChildElement(kind)) extents(e->FirstChildElement("geometry"), lint, true);
    }
  }
  const XMLElement* visual = link->FirstChildElement("visual");
  const XMLElement* collision = link->FirstChildElement("collision");
  const auto v = visual ? extents(visual->FirstChildElement("geometry"), lint, true) : std::nullopt;
  const auto c = collision ? extents(collision->FirstChildElement("geometry"), lint, true) : std::nullopt;
  if (visual != nullptr && collision == nullptr) {
    lint.warning(link, "link '" + name + "' has a visual but no collision geometry: it collides with nothing");
  }
  if (!v || !c) return;
  const Eigen::Vector3d d = (*c - *v).cwiseAbs();
  const Eigen::Vector3d allowed = (lint.options().geometry_tolerance * v->array())
                                      .max(lint.options().geometry_margin_m)
                                      .matrix();
  if ((d.array() > allowed.array()).any()) {
    lint.warning(collision, "link '" + name + "': collision geometry " + size3(*c) + " differs from the visual " +
                                size3(*v) + " by " + size3(d));
  }
}

// ---- links and joints -------------------------------------------------------------------------

void checkInertial(const XMLElement* link, const std::string& name, Linter& lint) {
  const XMLElement* inertial = link->FirstChildElement("inertial");
  if (inertial == nullptr) {
    lint.error(link, "moving link '" + name + "' has no <inertial>: MuJoCo would make it massless or guess from geometry");
    return;
  }
  const XMLElement* mass = inertial->FirstChildElement("mass");
  const std::optional<double> m = mass ? lint.number(mass, "value") : std::nullopt;
  if (!m || *m <= 0) {
    lint.error(mass ? mass : inertial, "moving link '" + name + "' has a missing or zero mass");
  }
  const XMLElement* inertia = inertial->FirstChildElement("inertia");
  if (inertia == nullptr) {
    lint.error(inertial, "moving link '" + name + "' has no <inertia>");
    return;
  }
  std::array<double, 6> I{};
  const char* keys[] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
  for (int k = 0; k < 6; ++k) {
    const std::optional<double> v = lint.number(inertia, keys[k]);
    if (!v) {
      if (inertia->Attribute(keys[k]) == nullptr) lint.error(inertia, "<inertia> of link '" + name + "' lacks " + keys[k]);
      return;
    }
    I[static_cast<size_t>(k)] = *v;
  }
  Eigen::Matrix3d M;
  M << I[0], I[1], I[2], I[1], I[3], I[4], I[2], I[4], I[5];
  const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(M).eigenvalues();
  if (eig.minCoeff() <= 0) {
    lint.error(inertia, "inertia of link '" + name + "' is not positive definite (principal moments " +
                            std::to_string(eig[0]) + ", " + std::to_string(eig[1]) + ", " + std::to_string(eig[2]) + ")");
    return;
  }
  // Principal moments of a real body: each at most the sum of the other two.
  const double slack = 1e-9 * eig.sum();
  if (eig[0] + eig[1] < eig[2] - slack) {
    lint.error(inertia, "inertia of link '" + name + "' fails the triangle inequality: principal moments " +
                            std::to_string(eig[0]) + " + " + std::to_string(eig[1]) + " < " + std::to_string(eig[2]) +
                            "; no body has it");
  }
}

void checkJoint(const XMLElement* joint, const std::string& name, const std::string& type, Linter& lint) {
  if (const XMLElement* mimic = joint->FirstChildElement("mimic")) {
    lint.warning(mimic, "joint '" + name + "' mimics '" + std::string(mimic->Attribute("joint") ? mimic->Attribute("joint") : "?") +
                            "': graspsim simulates every joint with its own actuator, and a mimic relation is not enforced");
  }
  if (type != "revolute" && type != "prismatic" && type != "continuous") return;
  const XMLElement* limit = joint->FirstChildElement("limit");
  if (limit == nullptr) {
    lint.error(joint, "joint '" + name + "' (" + type + ") has no <limit>: effort and velocity are required");
    return;
  }
  const std::optional<double> effort = lint.number(limit, "effort"), velocity = lint.number(limit, "velocity");
  if (!effort || *effort <= 0) lint.error(limit, "joint '" + name + "' has a zero or missing effort (its torque limit)");
  if (!velocity || *velocity <= 0) lint.error(limit, "joint '" + name + "' has a zero or missing velocity limit");
  if (type == "continuous") return;
  const std::optional<double> lower = lint.number(limit, "lower"), upper = lint.number(limit, "upper");
  if (!lower || !upper) {
    lint.error(limit, "joint '" + name + "' (" + type + ") needs lower and upper limits");
  } else if (*lower >= *upper) {
    lint.error(limit, "joint '" + name + "' has lower limit " + std::to_string(*lower) + " >= upper " + std::to_string(*upper));
  }
}

void checkUrdf(const XMLElement* robot, Linter& lint) {
  lint.checkAttributes(robot);
  std::map<std::string, const XMLElement*> links, joints;
  for (const XMLElement* l = robot->FirstChildElement("link"); l != nullptr; l = l->NextSiblingElement("link")) {
    const char* name = l->Attribute("name");
    if (name == nullptr) {
      lint.error(l, "<link> without a name");
      continue;
    }
    if (!links.emplace(name, l).second) lint.error(l, "duplicate link name '" + std::string(name) + "'");
  }
  std::map<std::string, std::string> parent_of;  // child link -> parent link
  std::map<std::string, std::string> type_of_parent_joint;
  for (const XMLElement* j = robot->FirstChildElement("joint"); j != nullptr; j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    const std::string jname = name ? name : "?";
    if (name == nullptr) lint.error(j, "<joint> without a name");
    else if (!joints.emplace(name, j).second) lint.error(j, "duplicate joint name '" + jname + "'");
    const char* type = j->Attribute("type");
    static const std::set<std::string> kTypes = {"revolute", "continuous", "prismatic", "fixed", "floating", "planar"};
    if (type == nullptr || kTypes.count(type) == 0) {
      lint.error(j, "joint '" + jname + "' has type '" + std::string(type ? type : "") +
                        "'; expected revolute, continuous, prismatic, fixed, floating or planar");
      continue;
    }
    const XMLElement* parent = j->FirstChildElement("parent");
    const XMLElement* child = j->FirstChildElement("child");
    const char* p = parent ? parent->Attribute("link") : nullptr;
    const char* c = child ? child->Attribute("link") : nullptr;
    if (p == nullptr || c == nullptr) {
      lint.error(j, "joint '" + jname + "' needs <parent link=...> and <child link=...>");
      continue;
    }
    for (const auto& [which, link] : {std::pair{parent, p}, std::pair{child, c}}) {
      if (links.count(link) == 0) lint.error(which, "joint '" + jname + "' names link '" + std::string(link) + "', which does not exist");
    }
    if (parent_of.count(c)) {
      lint.error(child, "link '" + std::string(c) + "' is the child of two joints: the links do not form a tree");
    } else {
      parent_of[c] = p;
      type_of_parent_joint[c] = type;
    }
    checkJoint(j, jname, type, lint);
  }
  // One root, and no cycle through the parents.
  std::vector<std::string> roots;
  std::set<std::string> in_reported_cycle;
  for (const auto& [name, element] : links) {
    if (parent_of.count(name) == 0) roots.push_back(name);
    if (in_reported_cycle.count(name)) continue;
    std::vector<std::string> path = {name};
    for (auto it = parent_of.find(name); it != parent_of.end(); it = parent_of.find(it->second)) {
      const auto again = std::find(path.begin(), path.end(), it->second);
      if (again != path.end()) {
        std::string cycle;
        for (auto c = again; c != path.end(); ++c) {
          cycle += (cycle.empty() ? "" : " <- ") + *c;
          in_reported_cycle.insert(*c);
        }
        if (again == path.begin()) lint.error(element, "link '" + name + "' is in a cycle of joints: " + cycle + " <- " + name);
        break;
      }
      path.push_back(it->second);
    }
  }
  if (roots.empty() && !links.empty()) lint.error(robot, "no link is the root: every link is some joint's child");
  if (roots.size() > 1) {
    // Each root after the first in the file is where the tree breaks.
    std::sort(roots.begin(), roots.end(), [&links](const std::string& a, const std::string& b) {
      return links.at(a)->GetLineNum() < links.at(b)->GetLineNum();
    });
    std::string list;
    for (const std::string& r : roots) list += (list.empty() ? "" : ", ") + r;
    for (size_t k = 1; k < roots.size(); ++k) {
      lint.error(links.at(roots[k]), "the links are not one tree: " + std::to_string(roots.size()) +
                                         " links have no parent (" + list + ")");
    }
  }
  for (const auto& [name, element] : links) {
    const auto t = type_of_parent_joint.find(name);
    if (t != type_of_parent_joint.end() && t->second != "fixed") checkInertial(element, name, lint);
    checkGeometry(element, name, lint);
  }
}

}  // namespace

std::optional<fs::path> urdfResourcePath(const std::string& name, const std::string& urdf_file,
                                         const std::map<std::string, std::string>& packages) {
  const fs::path dir = fs::path(urdf_file).parent_path();
  if (name.rfind("package://", 0) == 0) {
    const std::string rest = name.substr(10);
    const size_t slash = rest.find('/');
    const std::string package = rest.substr(0, slash), inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    if (const auto it = packages.find(package); it != packages.end()) return fs::path(it->second) / inside;
    std::error_code ec;
    for (fs::path p = fs::absolute(dir, ec); !p.empty(); p = p.parent_path()) {
      if (p.filename() == package) return p / inside;
      if (p == p.parent_path()) break;
    }
    return std::nullopt;
  }
  if (name.rfind("file://", 0) == 0) return fs::path(name.substr(7));
  return fs::path(name).is_absolute() ? fs::path(name) : dir / name;
}

std::string LintFinding::str() const {
  if (file.empty()) return message;  // already "file:line: severity: message"
  return file + ":" + std::to_string(line) + ": " + (severity == Severity::kError ? "error" : "warning") + ": " + message;
}

int LintReport::errors() const {
  return static_cast<int>(std::count_if(findings.begin(), findings.end(),
                                        [](const LintFinding& f) { return f.severity == LintFinding::Severity::kError; }));
}

LintReport lintUrdf(const std::string& path, const LintOptions& options) {
  LintReport report;
  const auto unreadable = [&](const std::string& why) {
    report.readable = false;
    report.findings.push_back({LintFinding::Severity::kError, path, 0, why});
    return report;
  };
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return unreadable("not a regular file");
  if (fs::file_size(path, ec) > kMaxFileBytes) return unreadable("larger than 64 MiB; not a robot description");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  tinyxml2::XMLDocument doc;
  const std::string s = text.str();
  if (doc.Parse(s.data(), s.size()) != tinyxml2::XML_SUCCESS) {
    report.readable = false;
    report.findings.push_back({LintFinding::Severity::kError, path, std::max(doc.ErrorLineNum(), 1),
                               std::string("not well-formed XML: ") + doc.ErrorName()});
    return report;
  }
  const XMLElement* root = doc.RootElement();
  const std::string name = root != nullptr ? root->Name() : "";
  Linter lint(path, options);
  if (name == "robot") {
    report.kind = "URDF";
    checkUrdf(root, lint);
  } else if (name == "mujoco") {
    report.kind = "MJCF";  // robot_lint's
  } else {
    return unreadable("the root element is <" + name + ">: neither a URDF (<robot>) nor an MJCF (<mujoco>)");
  }
  std::vector<LintFinding> found = lint.take();
  report.findings.insert(report.findings.end(), found.begin(), found.end());
  std::stable_sort(report.findings.begin(), report.findings.end(),
                   [](const LintFinding& a, const LintFinding& b) { return a.line < b.line; });
  return report;
}

}  // namespace graspsim::robot_files
