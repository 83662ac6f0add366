// The scenario's sections (robot, gripper, table, objects, cameras, task, success, budgets),
// parsed and validated over the YAML diagnostics layer; custom stage trees are parsed against
// the stage catalogue (sim/stage_catalogue.cc), sampling is sim/sample.cc.
#include "sim/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sim/camera.h"
#include "sim/colour.h"
#include "sim/object_mesh.h"
#include "sim/stage_parser.h"
#include "sim/yaml_diagnostics.h"

namespace graspsim::sim {

std::string SourceLoc::str() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

double Distribution::sample(std::mt19937_64& rng) const {
  switch (kind) {
    case Kind::kFixed: return a;
    case Kind::kUniform: return std::uniform_real_distribution<double>(a, b)(rng);
    case Kind::kNormal: return std::normal_distribution<double>(a, b)(rng);
  }
  return a;
}

double Distribution::lo() const {
  return kind == Kind::kFixed ? a : kind == Kind::kUniform ? a : a - 3.0 * b;
}
double Distribution::hi() const {
  return kind == Kind::kFixed ? a : kind == Kind::kUniform ? b : a + 3.0 * b;
}

const char* shapeName(ShapeKind shape) {
  switch (shape) {
    case ShapeKind::kCylinder: return "cylinder";
    case ShapeKind::kBox: return "box";
    case ShapeKind::kMesh: return "mesh";
  }
  return "cylinder";
}

const char* taskTypeName(TaskType type) {
  switch (type) {
    case TaskType::kPick: return "pick";
    case TaskType::kPickPlace: return "pick_place";
    case TaskType::kCustom: return "custom";
  }
  return "pick";
}

const StageProperty* StageSpec::find(const std::string& key) const {
  const auto it = properties.find(key);
  return it == properties.end() ? nullptr : &it->second;
}

std::optional<double> StageSpec::number(const std::string& key) const {
  const StageProperty* p = find(key);
  if (!p || !std::holds_alternative<double>(p->value)) return std::nullopt;
  return std::get<double>(p->value);
}

double StageSpec::number(const std::string& key, double fallback) const {
  return number(key).value_or(fallback);
}

std::optional<std::string> StageSpec::text(const std::string& key) const {
  const StageProperty* p = find(key);
  if (!p || !std::holds_alternative<std::string>(p->value)) return std::nullopt;
  return std::get<std::string>(p->value);
}

std::string StageSpec::text(const std::string& key, const std::string& fallback) const {
  return text(key).value_or(fallback);
}

std::vector<double> StageSpec::vec(const std::string& key) const {
  const StageProperty* p = find(key);
  if (!p || !std::holds_alternative<std::vector<double>>(p->value)) return {};
  return std::get<std::vector<double>>(p->value);
}

std::vector<std::string> StageSpec::texts(const std::string& key) const {
  const StageProperty* p = find(key);
  if (!p || !std::holds_alternative<std::vector<std::string>>(p->value)) return {};
  return std::get<std::vector<std::string>>(p->value);
}

ScenarioError::ScenarioError(std::vector<std::string> errors)
    : std::runtime_error(yaml::join(errors, "\n")), errors_(std::move(errors)) {}

namespace {

using namespace yaml;

// ---- sections ------------------------------------------------------------------------------

void parseModelPath(Parser& p, Fields& f, RobotSpec& robot) {
  namespace fs = std::filesystem;
  const std::optional<std::string> model = f.text("model", kRequired);
  if (!model) return;
  fs::path path(*model);
  if (path.is_relative()) path = fs::path(p.file()).parent_path() / path;
  std::error_code ec;
  path = fs::absolute(path, ec).lexically_normal();
  if (ec || !fs::is_regular_file(path, ec)) {
    p.error(f.get("model")->Mark(),
            "'robot.model': model file '" + path.string() + "' does not exist");
    return;
  }
  robot.model = path.string();
}

// A name of the model at key (a string), remembered with its place.
void parseModelName(Parser& p, Fields& f, std::string_view key, std::string& out, RobotNames& names) {
  if (const std::optional<std::string> v = f.text(key)) {
    out = *v;
    names.locs[f.path(key)] = p.loc(f.get(key)->Mark());
  }
}

// robot.names.joints / actuators: one name per arm joint. A list given but invalid leaves `out`
// empty (not the default): the arm's joint count is then unknown, and the checks of the lists
// that follow it (actuators, home, gains, stage joints) are skipped rather than made against the
// bundled arm's six.
void parseArmNames(Parser& p, Fields& f, std::string_view key, std::vector<std::string>& out, RobotNames& names) {
  const std::optional<YAML::Node> n = f.get(key);
  if (!n) return;
  const std::string path = f.path(key);
  const auto parsed = p.sequence(*n, path, "names", kMinArmDof, kMaxArmDof,
                                 [&](const YAML::Node& e, const std::string& ep) { return p.text(e, ep); });
  if (!parsed) {
    out.clear();
    return;
  }
  out = *parsed;
  for (size_t i = 0; i < out.size(); ++i) names.locs[path + "[" + std::to_string(i) + "]"] = p.loc((*n)[i].Mark());
}

template <size_t N>
void parseModelNames(Parser& p, Fields& f, std::string_view key, std::array<std::string, N>& out,
                     RobotNames& names) {
  const std::optional<YAML::Node> n = f.get(key);
  if (!n) return;
  const std::string path = f.path(key);
  const auto parsed = p.elements<N>(*n, path, "names", [&](const YAML::Node& e, const std::string& ep) {
    return p.text(e, ep);
  });
  if (!parsed) return;
  for (size_t i = 0; i < N; ++i) {
    out[i] = (*parsed)[i];
    names.locs[path + "[" + std::to_string(i) + "]"] = p.loc((*n)[i].Mark());
  }
}

// flange / tcp: a site name, or {body: NAME, offset: [x, y, z]}.
void parseFrame(Parser& p, Fields& f, std::string_view key, RobotFrame& out, RobotNames& names) {
  const std::optional<YAML::Node> n = f.get(key);
  if (!n) return;
  const std::string path = f.path(key);
  names.locs[path] = p.loc(n->Mark());
  if (!n->IsMap()) {
    if (const std::optional<std::string> site = p.text(*n, path)) out = RobotFrame{*site, "", Eigen::Vector3d::Zero()};
    return;
  }
  Fields frame(p, *n, path);
  frame.allowOnly({"body", "offset"});
  const std::optional<std::string> body = frame.text("body", kRequired);
  const auto offset = frame.numbers<3>("offset", kFrameOffset);
  if (body) out = RobotFrame{"", *body, offset ? Eigen::Vector3d((*offset)[0], (*offset)[1], (*offset)[2]) : Eigen::Vector3d::Zero()};
}

void parseRobotNames(Parser& p, const YAML::Node& n, RobotNames& names) {
  Fields f(p, n, "robot.names");
  if (!f.isMap()) return;
  f.allowOnly({"joints", "actuators", "base", "flange", "tcp", "gripper"});
  parseArmNames(p, f, "joints", names.joints, names);
  parseArmNames(p, f, "actuators", names.actuators, names);
  const size_t joints = names.joints.size(), actuators = names.actuators.size();
  if (joints != 0 && actuators != 0 && joints != actuators) {
    if (f.get("actuators")) {
      p.error(f.get("actuators")->Mark(), "'robot.names.actuators' must name one actuator per arm joint: " +
                                              std::to_string(actuators) + " actuators for the " +
                                              std::to_string(joints) + " joints of 'robot.names.joints'");
    } else {
      p.error(f.get("joints")->Mark(), "'robot.names.joints' names " + std::to_string(joints) +
                                           " joints: 'robot.names.actuators' must then name their actuators (its "
                                           "default names the bundled arm's " + std::to_string(actuators) + ")");
    }
  }
  parseModelName(p, f, "base", names.base, names);
  parseFrame(p, f, "flange", names.flange, names);
  parseFrame(p, f, "tcp", names.tcp, names);
  if (const std::optional<YAML::Node> g = f.get("gripper")) {
    Fields gripper(p, *g, "robot.names.gripper");
    if (!gripper.isMap()) return;
    gripper.allowOnly({"body", "joints", "bodies", "pads", "actuator"});
    parseModelName(p, gripper, "body", names.gripper_body, names);
    parseModelNames(p, gripper, "joints", names.finger_joints, names);
    parseModelNames(p, gripper, "bodies", names.finger_bodies, names);
    parseModelNames(p, gripper, "pads", names.pads, names);
    parseModelName(p, gripper, "actuator", names.gripper_actuator, names);
  }
}

// robot.packages: {NAME: FOLDER}, each folder relative to the scenario file and existing.
void parsePackages(Parser& p, const YAML::Node& n, std::map<std::string, std::string>& packages) {
  namespace fs = std::filesystem;
  Fields f(p, n, "robot.packages");
  if (!f.isMap()) return;
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) continue;  // Fields reported it
    const std::string key = kv.first.Scalar();
    const std::optional<std::string> dir = f.text(key);
    if (!dir) continue;
    fs::path path(*dir);
    if (path.is_relative()) path = fs::path(p.file()).parent_path() / path;
    std::error_code ec;
    path = fs::absolute(path, ec).lexically_normal();
    if (ec || !fs::is_directory(path, ec)) {
      p.error(kv.second.Mark(), "'robot.packages." + key + "': folder '" + path.string() + "' does not exist");
      continue;
    }
    packages[key] = path.string();
  }
}

void parseRobot(Parser& p, const YAML::Node& n, RobotSpec& robot) {
  Fields f(p, n, "robot");
  if (!f.isMap()) return;
  f.allowOnly({"model", "base", "home", "gains", "names", "packages"});
  if (const std::optional<YAML::Node> names = f.get("names")) parseRobotNames(p, *names, robot.names);
  if (const std::optional<YAML::Node> packages = f.get("packages")) parsePackages(p, *packages, robot.packages);
  robot.loc = p.loc(n.Mark());
  parseModelPath(p, f, robot);
  if (const std::optional<YAML::Node> base_node = f.get("base")) {
    Fields base(p, *base_node, "robot.base");
    if (base.isMap()) {
      base.allowOnly({"position", "yaw_deg"});
      if (const auto pos = base.numbers<3>("position", kWorldCoordinate)) {
        robot.base_position = Eigen::Vector3d((*pos)[0], (*pos)[1], (*pos)[2]);
      }
      assign(robot.base_yaw_deg, base.number("yaw_deg", kAngleDeg));
    }
  }
  const size_t dof = robot.names.joints.size();
  if (const auto home = f.numberList("home", kMinArmDof, kMaxArmDof, kAnyValue, kRequired)) {
    robot.home = *home;
    if (dof != 0 && home->size() != dof) {
      p.error(f.get("home")->Mark(), "'robot.home' must give one angle per arm joint: " + std::to_string(home->size()) +
                                         " values for the " + std::to_string(dof) + " joints of 'robot.names.joints'");
    }
  }
  if (const std::optional<YAML::Node> gains_node = f.get("gains")) {
    Fields gains(p, *gains_node, "robot.gains");
    if (gains.isMap()) {
      gains.allowOnly({"kp", "kd"});
      const auto kp = gains.numberList("kp", kMinArmDof, kMaxArmDof, kJointStiffness, kRequired);
      const auto kd = gains.numberList("kd", kMinArmDof, kMaxArmDof, kJointDamping, kRequired);
      for (const auto& [key, list] : {std::pair{"kp", kp}, std::pair{"kd", kd}}) {
        if (list && dof != 0 && list->size() != dof) {
          p.error(gains.get(key)->Mark(), "'robot.gains." + std::string(key) + "' must give one gain per arm joint: " +
                                              std::to_string(list->size()) + " values for the " + std::to_string(dof) +
                                              " joints of 'robot.names.joints'");
        }
      }
      if (kp && kd) {
        robot.kp = *kp;
        robot.kd = *kd;
      }
    }
  }
}

void parseGripper(Parser& p, const YAML::Node& n, GripperSpec& gripper) {
  Fields f(p, n, "gripper");
  if (!f.isMap()) return;
  f.allowOnly({"grip_force", "open_force"});
  gripper.loc = p.loc(n.Mark());
  assign(gripper.grip_force, f.number("grip_force", kForce));
  assign(gripper.open_force, f.number("open_force", kForce));
}

// Returns whether the table is error-free: objects are checked against it only then.
bool parseTable(Parser& p, const YAML::Node& n, TableSpec& table) {
  const size_t errors_before = p.errorCount();
  Fields f(p, n, "table");
  if (!f.isMap()) return false;
  f.allowOnly({"size", "center", "height"},
              {{"friction", "is not a table setting: an object's 'friction' is the friction of its contacts with "
                            "the table and the pads"}});
  table.loc = p.loc(n.Mark());
  assign(table.size, f.numbers<2>("size", kTableSide));
  assign(table.center_xy, f.numbers<2>("center", kWorldCoordinate));
  assign(table.height, f.number("height", kWorldCoordinate));
  return p.errorCount() == errors_before;
}

// A base below the table top, inside its footprint, puts the arm in the table: every motion
// collides, and the planner searched until its budget (issue 16).
void checkBaseAboveTable(Parser& p, const RobotSpec& robot, const TableSpec& table) {
  const Eigen::Vector3d& b = robot.base_position;
  const bool over = std::abs(b.x() - table.center_xy[0]) < table.size[0] / 2 &&
                    std::abs(b.y() - table.center_xy[1]) < table.size[1] / 2;
  if (over && b.z() < table.height - 1e-9) {
    std::ostringstream m;
    m << "the robot base at z = " << b.z() << " m is below the table top (z = " << table.height
      << " m) and inside its footprint; mount the robot on the table (base z >= table height) or beside it";
    p.error(robot.loc, m.str());
  }
}

std::optional<ShapeKind> parseShape(Parser& p, Fields& f) {
  const std::optional<std::string> shape = f.text("shape", kRequired);
  if (!shape) return std::nullopt;
  if (*shape == "cylinder") return ShapeKind::kCylinder;
  if (*shape == "box") return ShapeKind::kBox;
  if (*shape == "mesh") return ShapeKind::kMesh;
  p.error(f.get("shape")->Mark(),
          keyName(f.path("shape")) + " must be one of: cylinder, box, mesh; got '" + *shape + "'");
  return std::nullopt;
}

std::vector<std::string_view> objectKeys(std::optional<ShapeKind> shape) {
  if (shape == ShapeKind::kCylinder) {
    return {"name",     "shape",    "radius",  "height", "mass",
            "friction", "position", "yaw_deg", "color",  "count"};
  }
  if (shape == ShapeKind::kBox) {
    return {"name", "shape", "size", "mass", "friction", "position", "yaw_deg", "color", "count"};
  }
  if (shape == ShapeKind::kMesh) {
    return {"name",     "shape",    "mesh",    "scale", "collision", "mass",
            "density",  "friction", "position", "yaw_deg", "color",   "count"};
  }
  // Shape unknown: accept the keys of every shape rather than guess which ones are wrong.
  return {"name", "shape",    "radius",   "height",  "size", "mesh", "scale", "collision", "mass", "density",
          "friction", "position", "yaw_deg", "color", "count"};
}

Misplaced misplacedShapeKeys(std::optional<ShapeKind> shape) {
  Misplaced out;
  if (shape != ShapeKind::kMesh) {
    const std::string why = std::string("is only valid for shape mesh (this object is a ") +
                            (shape ? shapeName(*shape) : "primitive") + ")";
    for (const char* key : {"mesh", "scale", "collision", "density"}) out.emplace_back(key, why);
  }
  if (shape == ShapeKind::kCylinder) {
    out.emplace_back("size", "is only valid for shape box (this object is a cylinder: give radius and height)");
  }
  if (shape == ShapeKind::kBox) {
    out.emplace_back("radius", "is only valid for shape cylinder (this object is a box: give size)");
    out.emplace_back("height", "is only valid for shape cylinder (a box's height is size[2])");
  }
  if (shape == ShapeKind::kMesh) {
    const std::string why = "is not for shape mesh: its size is the mesh file's times 'scale'";
    for (const char* key : {"radius", "height", "size"}) out.emplace_back(key, why);
  }
  return out;
}

// A file named by key `path` (relative to the scenario file), absolute; nullopt (reported) when
// it is not a regular file.
std::optional<std::string> scenarioFile(Parser& p, const YAML::Node& n, const std::string& path) {
  namespace fs = std::filesystem;
  const std::optional<std::string> text = p.text(n, path);
  if (!text) return std::nullopt;
  fs::path file(*text);
  if (file.is_relative()) file = fs::path(p.file()).parent_path() / file;
  std::error_code ec;
  file = fs::absolute(file, ec).lexically_normal();
  if (ec || !fs::exists(file, ec)) {
    p.error(n.Mark(), keyName(path) + ": file '" + file.string() + "' does not exist");
    return std::nullopt;
  }
  if (!fs::is_regular_file(file, ec)) {
    p.error(n.Mark(), keyName(path) + ": '" + file.string() + "' is not a regular file");
    return std::nullopt;
  }
  return file.string();
}

constexpr Range kMeshScale{0.0, 100.0, true, false};
constexpr Range kDensity{1.0, 50000.0, false, false};  // kg/m^3: foam to tungsten
constexpr double kMaxHullToMeshVolume = 1.2;
constexpr int kManyHullVertices = 20000;

// mesh, collision, scale, mass | density of a mesh object; its geometry is read here, so that a
// bad file is an error at its key, before any episode.
void parseMeshObject(Parser& p, Fields& f, ObjectSpec& o) {
  const std::optional<YAML::Node> mesh_node = f.get("mesh", kRequired);
  const std::optional<std::string> mesh = mesh_node ? scenarioFile(p, *mesh_node, f.path("mesh")) : std::nullopt;
  std::vector<std::string> parts;
  bool parts_ok = true;
  if (const std::optional<YAML::Node> list = f.get("collision")) {
    if (!list->IsSequence() || list->size() == 0 || list->size() > 64) {
      p.error(list->Mark(), keyName(f.path("collision")) +
                                " must be a list of 1 to 64 mesh files (convex parts), got " + describe(*list));
      parts_ok = false;
    } else {
      for (std::size_t i = 0; i < list->size(); ++i) {
        const auto part = scenarioFile(p, (*list)[i], f.path("collision") + "[" + std::to_string(i) + "]");
        parts_ok = parts_ok && part.has_value();
        if (part) parts.push_back(*part);
      }
    }
  }
  assign(o.scale, f.distribution("scale", kMeshScale));
  const bool has_mass = f.get("mass").has_value(), has_density = f.get("density").has_value();
  if (has_mass == has_density) {
    p.error(f.node().Mark(), keyName(f.path("mass")) + " or " + keyName(f.path("density")) +
                                 ": a mesh object needs exactly one of them, got " + (has_mass ? "both" : "neither"));
  }
  if (has_mass) assign(o.mass, f.distribution("mass", kObjectMass, kRequired));
  if (has_density) {
    if (const auto d = f.distribution("density", kDensity)) o.density = *d;
  }
  if (!mesh || !parts_ok) return;
  o.mesh_files = {*mesh};
  o.mesh_files.insert(o.mesh_files.end(), parts.begin(), parts.end());
  try {
    o.mesh = loadObjectMesh(*mesh, parts);
  } catch (const MeshError& e) {
    // Which file failed: the visual mesh or one part.
    std::string key = f.path("mesh");
    YAML::Mark mark = mesh_node->Mark();
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (e.file() == parts[i]) {
        key = f.path("collision") + "[" + std::to_string(i) + "]";
        mark = (*f.get("collision"))[i].Mark();
      }
    }
    p.error(mark, keyName(key) + ": " + e.what());
    return;
  }
  const ObjectMesh& m = *o.mesh;
  const Eigen::Vector3d extent = m.bounds.sizes();
  const double lo = o.scale.lo(), hi = o.scale.hi();
  const YAML::Mark scale_mark = f.get("scale") ? f.get("scale")->Mark() : mesh_node->Mark();
  if (lo <= 0 || extent.minCoeff() * lo < kObjectLength.min || extent.maxCoeff() * hi > kObjectLength.max) {
    std::ostringstream m2;
    m2 << keyName(f.path("mesh")) << " scaled by " << fmtNumber(lo) << " to " << fmtNumber(hi) << " is "
       << extent.x() * lo << " x " << extent.y() * lo << " x " << extent.z() * lo << " m to " << extent.x() * hi
       << " x " << extent.y() * hi << " x " << extent.z() * hi << " m; every extent must be "
       << kObjectLength.str() << " (is the file in millimetres? give scale: 0.001)";
    p.error(scale_mark, m2.str());
    return;
  }
  o.height = lo == hi ? Distribution::fixed(extent.z() * lo)
                      : Distribution{Distribution::Kind::kUniform, extent.z() * lo, extent.z() * hi, p.loc(scale_mark)};
  if (o.density) {
    const double mass_lo = o.density->lo() * m.solid.volume * lo * lo * lo;
    const double mass_hi = o.density->hi() * m.solid.volume * hi * hi * hi;
    if (!kObjectMass.contains(mass_lo) || !kObjectMass.contains(mass_hi)) {
      p.error(f.get("density")->Mark(), keyName(f.path("density")) + " gives a mass of " + fmtNumber(mass_lo) +
                                            " to " + fmtNumber(mass_hi) + " kg; it must be " + kObjectMass.str());
    }
  }
  if (m.parts.empty() && m.closed && m.hull_volume > kMaxHullToMeshVolume * m.mesh_volume) {
    std::ostringstream w;
    w << std::setprecision(3) << keyName(f.path("mesh")) << ": the mesh collides as its convex hull (MuJoCo's rule), "
      << m.hull_volume / m.mesh_volume << " times its own volume; give 'collision:' convex parts for a concave object";
    p.warning(mesh_node->Mark(), w.str());
  }
  if (m.largest_hull_vertices > kManyHullVertices) {
    p.warning(mesh_node->Mark(), keyName(f.path("mesh")) + ": a convex hull of " +
                                     std::to_string(m.largest_hull_vertices) +
                                     " vertices; MuJoCo 2.2 compiles a mesh in time that grows with the square of "
                                     "that, and every episode compiles its scene (seconds each above about " +
                                     std::to_string(kManyHullVertices) + "): decimate the mesh");
  }
  if (!m.closed) {
    p.warning(mesh_node->Mark(), keyName(f.path("mesh")) +
                                     ": the mesh is not closed (an edge without its opposite face), so its mass "
                                     "and inertia come from its convex hull");
  }
}

void parseObjectSize(Fields& f, std::optional<ShapeKind> shape, ObjectSpec& o) {
  if (shape == ShapeKind::kCylinder) {
    assign(o.radius, f.distribution("radius", kObjectRadius, kRequired));
    assign(o.height, f.distribution("height", kObjectLength, kRequired));
  } else if (shape == ShapeKind::kBox) {
    if (const auto size = f.distributions<3>("size", kObjectLength, kRequired)) {
      o.size_xy = {(*size)[0], (*size)[1]};
      o.height = (*size)[2];
    }
  }
}

// The largest footprint radius over the support: a box's is its half-diagonal, a mesh's its
// farthest vertex from the z axis through its origin.
double maxFootprintRadius(const ObjectSpec& o) {
  if (o.shape == ShapeKind::kCylinder) return o.radius.hi();
  if (o.shape == ShapeKind::kMesh) return o.mesh ? o.mesh->radial_extent * o.scale.hi() : 0.0;
  return 0.5 * std::hypot(o.size_xy[0].hi(), o.size_xy[1].hi());
}

// The footprint at every corner of the position support must lie on the table.
void checkOnTable(Parser& p, const Fields& f, const TableSpec& table, const ObjectSpec& o) {
  const double r = maxFootprintRadius(o);
  const double x0 = table.center_xy[0] - table.size[0] / 2;
  const double x1 = table.center_xy[0] + table.size[0] / 2;
  const double y0 = table.center_xy[1] - table.size[1] / 2;
  const double y1 = table.center_xy[1] + table.size[1] / 2;
  const bool on = o.xy[0].lo() - r >= x0 && o.xy[0].hi() + r <= x1 && o.xy[1].lo() - r >= y0 &&
                  o.xy[1].hi() + r <= y1;
  if (on) return;
  p.error(f.get("position")->Mark(),
          keyName(f.path("position")) + " puts object '" + o.name + "' (footprint radius " +
              fmtNumber(r) + " m) off the table: x in [" + fmtNumber(o.xy[0].lo()) + ", " +
              fmtNumber(o.xy[0].hi()) + "], y in [" + fmtNumber(o.xy[1].lo()) + ", " +
              fmtNumber(o.xy[1].hi()) + "], table x in [" + fmtNumber(x0) + ", " + fmtNumber(x1) +
              "], y in [" + fmtNumber(y0) + ", " + fmtNumber(y1) + "]");
}

constexpr Range kCount{1.0, 1000.0, false, false};

void parseCount(Parser& p, Fields& f, ObjectSpec& o) {
  const auto count = f.integers<2>("count", kCount);
  if (!count) return;
  if ((*count)[0] > (*count)[1]) {
    p.error(f.get("count")->Mark(), keyName(f.path("count")) +
                                        " must be [lo, hi] with lo <= hi, got [" +
                                        std::to_string((*count)[0]) + ", " +
                                        std::to_string((*count)[1]) + "]");
    return;
  }
  o.count = {static_cast<int>((*count)[0]), static_cast<int>((*count)[1])};
}

void parseObject(Parser& p, const YAML::Node& n, const std::string& path, const TableSpec* table,
                 ObjectSpec& o) {
  const size_t errors_before = p.errorCount();
  Fields f(p, n, path);
  if (!f.isMap()) return;
  o.loc = p.loc(n.Mark());
  assign(o.name, f.name("name", kRequired));
  const std::optional<ShapeKind> shape = parseShape(p, f);
  f.allowOnly(objectKeys(shape), misplacedShapeKeys(shape));
  if (shape) o.shape = *shape;
  if (shape == ShapeKind::kMesh) {
    parseMeshObject(p, f, o);
  } else {
    parseObjectSize(f, shape, o);
    assign(o.mass, f.distribution("mass", kObjectMass, kRequired));
  }
  o.friction = Distribution::fixed(1.0);
  assign(o.friction, f.distribution("friction", kFriction));
  assign(o.xy, f.distributions<2>("position", kWorldCoordinate, kRequired));
  assign(o.yaw_deg, f.distribution("yaw_deg", kAngleDeg));
  if (const auto rgba = f.numbers<4>("color", kUnit)) {
    for (size_t i = 0; i < 4; ++i) o.rgba[i] = static_cast<float>((*rgba)[i]);
  }
  parseCount(p, f, o);
  // Only a fully valid object on a valid table can be checked for its placement.
  if (table && p.errorCount() == errors_before) checkOnTable(p, f, *table, o);
}

// Reports a second use of a name in the list `list` ("objects") at `n`; `seen` holds the
// names so far, one per entry.
void checkUniqueName(Parser& p, const YAML::Node& n, const std::string& list, size_t index,
                     const std::string& name, std::vector<std::string>& seen) {
  const auto first = std::find(seen.begin(), seen.end(), name);
  if (first != seen.end()) {
    p.error(n.Mark(), "'" + list + "[" + std::to_string(index) + "].name' '" + name +
                          "' is already used by " + list + "[" +
                          std::to_string(first - seen.begin()) + "]");
  }
  seen.push_back(name);
}

// Whether `name` is "base_k" for some k in [1, hi].
bool isCopyName(const std::string& name, const std::string& base, int hi) {
  if (name.size() <= base.size() + 1 || name.compare(0, base.size(), base) != 0 ||
      name[base.size()] != '_') {
    return false;
  }
  int k = 0;
  const char* first = name.data() + base.size() + 1;
  const char* last = name.data() + name.size();
  const auto [end, ec] = std::from_chars(first, last, k);
  return ec == std::errc() && end == last && *first != '0' && k >= 1 && k <= hi;
}

// The copies of a counted object are named base_1 .. base_n: no other object may have one of
// those names. (Two copy names cannot collide unless the bases are equal, reported already.)
void checkCopyNames(Parser& p, const YAML::Node& list, const std::vector<ObjectSpec>& objects) {
  for (size_t i = 0; i < objects.size(); ++i) {
    if (!objects[i].count || objects[i].name.empty()) continue;
    for (size_t j = 0; j < objects.size(); ++j) {
      if (objects[j].count || !isCopyName(objects[j].name, objects[i].name, (*objects[i].count)[1])) {
        continue;
      }
      std::string message = "'objects[" + std::to_string(j) + "].name' '";
      message.append(objects[j].name);
      message.append("' is also the name of a copy of objects[" + std::to_string(i) + "] ('");
      message.append(objects[i].name);
      message.append("' with a count)");
      p.error(list[j]["name"].Mark(), message);
    }
  }
}

void parseObjects(Parser& p, const YAML::Node& n, const TableSpec* table,
                  std::vector<ObjectSpec>& objects) {
  if (!n.IsSequence() || n.size() == 0) {
    p.error(n.Mark(), "'objects' must be a non-empty list of objects, got " + describe(n));
    return;
  }
  std::vector<std::string> names;
  for (const YAML::Node& element : n) {
    const std::string path = "objects[" + std::to_string(objects.size()) + "]";
    ObjectSpec& o = objects.emplace_back();
    parseObject(p, element, path, table, o);
    if (!o.name.empty()) {
      checkUniqueName(p, element["name"], "objects", objects.size() - 1, o.name, names);
    }
  }
  checkCopyNames(p, n, objects);
}

void parseCameraNoise(Parser& p, const YAML::Node& n, const std::string& path, CameraNoise& noise) {
  Fields f(p, n, path);
  if (!f.isMap()) return;
  f.allowOnly({"depth_sigma", "dropout"});
  assign(noise.depth_sigma, f.number("depth_sigma", kNonNegative));
  assign(noise.dropout, f.number("dropout", kFraction));
}

void parseQuaternion(Parser& p, Fields& f, CameraSpec& c) {
  const auto q = f.numbers<4>("quaternion");
  if (!q) return;
  const Eigen::Quaterniond quat((*q)[0], (*q)[1], (*q)[2], (*q)[3]);
  if (quat.norm() < 1e-9) {
    p.error(f.get("quaternion")->Mark(),
            keyName(f.path("quaternion")) + " must have a non-zero norm");
    return;
  }
  c.quaternion = quat.normalized();
}

// A look-at point that can coincide with the camera gives no viewing direction.
void checkLookAtApart(Parser& p, Fields& f, const CameraSpec& c) {
  bool can_coincide = true;
  for (size_t i = 0; i < 3; ++i) {
    const Distribution& a = c.position[i];
    const Distribution& b = (*c.look_at)[i];
    can_coincide = can_coincide && a.lo() <= b.hi() && b.lo() <= a.hi();
  }
  if (can_coincide) {
    p.error(f.get("look_at")->Mark(),
            keyName(f.path("look_at")) + " can coincide with the camera position");
  }
}

void parseCameraOrientation(Parser& p, Fields& f, CameraSpec& c, bool position_ok) {
  const bool has_look_at = f.get("look_at").has_value();
  const bool has_quaternion = f.get("quaternion").has_value();
  if (has_look_at == has_quaternion) {
    p.error(f.node().Mark(), f.where() + " must give exactly one of look_at, quaternion; got " +
                                 (has_look_at ? "both" : "neither"));
    return;
  }
  if (has_quaternion) return parseQuaternion(p, f, c);
  c.look_at = f.distributions<3>("look_at");
  if (c.look_at && position_ok) checkLookAtApart(p, f, c);
}

void checkClippingPlanes(Parser& p, Fields& f, const CameraSpec& c) {
  if (c.near < c.far) return;
  const YAML::Mark at = (f.get("far") ? f.get("far") : f.get("near"))->Mark();
  p.error(at, keyName(f.path("far")) + " must be greater than near, got near " + fmtNumber(c.near) +
                  " and far " + fmtNumber(c.far));
}

void parseCamera(Parser& p, const YAML::Node& n, const std::string& path, CameraSpec& c) {
  Fields f(p, n, path);
  if (!f.isMap()) return;
  f.allowOnly({"name", "resolution", "fovy_deg", "position", "look_at", "quaternion", "near", "far",
               "shadows", "noise"});
  c.loc = p.loc(n.Mark());
  assign(c.name, f.name("name", kRequired));
  if (const auto res = f.integers<2>("resolution", kPixels, kRequired)) {
    c.width = static_cast<int>((*res)[0]);
    c.height = static_cast<int>((*res)[1]);
  }
  assign(c.fovy_deg, f.number("fovy_deg", kFieldOfView, kRequired));
  const auto position = f.distributions<3>("position", kWorldCoordinate, kRequired);
  assign(c.position, position);
  parseCameraOrientation(p, f, c, position.has_value());
  const auto near = f.number("near", kPositive);
  const auto far = f.number("far", kPositive);
  assign(c.near, near);
  assign(c.far, far);
  // Compare only values that parsed; a bad one has its own message.
  const bool near_ok = near || !f.get("near"), far_ok = far || !f.get("far");
  if (near_ok && far_ok) checkClippingPlanes(p, f, c);
  assign(c.shadows, f.boolean("shadows"));
  if (const auto noise = f.get("noise")) parseCameraNoise(p, *noise, f.path("noise"), c.noise);
}

void parseCameras(Parser& p, const YAML::Node& n, std::vector<CameraSpec>& cameras) {
  if (!n.IsSequence()) {
    p.error(n.Mark(), "'cameras' must be a list of cameras, got " + describe(n));
    return;
  }
  std::vector<std::string> names;
  for (const YAML::Node& element : n) {
    const std::string path = "cameras[" + std::to_string(cameras.size()) + "]";
    CameraSpec& c = cameras.emplace_back();
    parseCamera(p, element, path, c);
    if (!c.name.empty()) {
      checkUniqueName(p, element["name"], "cameras", cameras.size() - 1, c.name, names);
    }
  }
}

// ---- task ----------------------------------------------------------------------------------

void checkTarget(Parser& p, const YAML::Node& n, const std::string& target,
                 const std::vector<ObjectSpec>& objects) {
  std::vector<std::string> names;
  for (const ObjectSpec& o : objects) {
    if (o.name == target) {
      if (o.count) {
        p.error(n.Mark(), "'task.target' names object '" + target +
                              "', which has a count; the target must be a single object");
      }
      return;
    }
    if (!o.name.empty()) names.push_back(o.name);
  }
  // Without any parsed object name the objects' own errors already say what is wrong.
  if (names.empty()) return;
  constexpr std::size_t kListed = 20;  // a clutter of hundreds is named by its first ones
  const auto listed_end = names.begin() + static_cast<std::ptrdiff_t>(std::min(names.size(), kListed));
  std::string listed = join(std::vector<std::string>(names.begin(), listed_end), ", ");
  if (names.size() > kListed) listed += ", ... (" + std::to_string(names.size() - kListed) + " more)";
  p.error(n.Mark(), "'task.target' names no object: '" + target + "'; objects are: " + listed);
}

std::optional<TaskType> parseTaskType(Parser& p, Fields& f) {
  const std::optional<std::string> type = f.text("type", kRequired);
  if (!type) return std::nullopt;
  for (const TaskType t : {TaskType::kPick, TaskType::kPickPlace, TaskType::kCustom}) {
    if (*type == taskTypeName(t)) return t;
  }
  p.error(f.get("type")->Mark(), "unknown task type '" + *type +
                                     "' in 'task.type'; expected one of: pick, pick_place, custom");
  return std::nullopt;
}

// approach: a number (min = max) or {min, max}, both > 0 and min <= max.
void parseApproach(Parser& p, Fields& f, TaskSpec& task) {
  const std::optional<YAML::Node> n = f.get("approach");
  if (!n) return;
  const std::string path = f.path("approach");
  if (!n->IsMap()) {
    if (!n->IsScalar()) {
      p.error(n->Mark(), keyName(path) + " must be a number or {min, max}, got " + describe(*n));
    } else if (const auto v = p.number(*n, path, kPositive)) {
      task.approach_min = task.approach_max = *v;
    }
    return;
  }
  Fields a(p, *n, path);
  a.allowOnly({"min", "max"});
  const auto lo = a.number("min", kPositive, kRequired);
  const auto hi = a.number("max", kPositive, kRequired);
  if (!lo || !hi) return;
  if (*lo > *hi) {
    p.error(n->Mark(), keyName(path) + " must have min <= max, got min " + fmtNumber(*lo) +
                           " and max " + fmtNumber(*hi));
    return;
  }
  task.approach_min = *lo;
  task.approach_max = *hi;
}

// One axis of place.region: [lo, hi] with lo < hi.
std::optional<std::array<double, 2>> parseInterval(Parser& p, Fields& f, std::string_view key) {
  const auto v = f.numbers<2>(key, kAnyValue, kRequired);
  if (!v) return std::nullopt;
  if ((*v)[0] >= (*v)[1]) {
    p.error(f.get(key)->Mark(), keyName(f.path(key)) + " must be [lo, hi] with lo < hi, got [" +
                                    fmtNumber((*v)[0]) + ", " + fmtNumber((*v)[1]) + "]");
    return std::nullopt;
  }
  return v;
}

void checkRegionOnTable(Parser& p, const YAML::Node& n, const TableSpec& t,
                        const PlaceSpec& place) {
  const double x0 = t.center_xy[0] - t.size[0] / 2, x1 = t.center_xy[0] + t.size[0] / 2;
  const double y0 = t.center_xy[1] - t.size[1] / 2, y1 = t.center_xy[1] + t.size[1] / 2;
  if (place.region_x[0] >= x0 && place.region_x[1] <= x1 && place.region_y[0] >= y0 &&
      place.region_y[1] <= y1) {
    return;
  }
  p.error(n.Mark(), "'task.place.region' is not on the table top: x in [" +
                        fmtNumber(place.region_x[0]) + ", " + fmtNumber(place.region_x[1]) +
                        "], y in [" + fmtNumber(place.region_y[0]) + ", " +
                        fmtNumber(place.region_y[1]) + "], table x in [" + fmtNumber(x0) + ", " +
                        fmtNumber(x1) + "], y in [" + fmtNumber(y0) + ", " + fmtNumber(y1) + "]");
}

constexpr Range kTiltDeg{0.0, 90.0, true, false};

std::optional<PlaceSpec> parsePlace(Parser& p, const YAML::Node& n, const TableSpec* table) {
  Fields f(p, n, "task.place");
  if (!f.isMap()) return std::nullopt;
  f.allowOnly({"region", "yaw_deg", "tolerance", "max_tilt_deg"});
  PlaceSpec place;
  place.loc = p.loc(n.Mark());
  if (const auto region = f.get("region", kRequired)) {
    Fields r(p, *region, "task.place.region");
    if (r.isMap()) {
      r.allowOnly({"x", "y"});
      const auto x = parseInterval(p, r, "x");
      const auto y = parseInterval(p, r, "y");
      assign(place.region_x, x);
      assign(place.region_y, y);
      if (x && y && table) checkRegionOnTable(p, *region, *table, place);
    }
  }
  assign(place.yaw_deg, f.distribution("yaw_deg", kAngleDeg));
  assign(place.tolerance, f.number("tolerance", kPositive));
  assign(place.max_tilt_deg, f.number("max_tilt_deg", kTiltDeg));
  return place;
}

Misplaced misplacedTaskKeys(std::optional<TaskType> type) {
  Misplaced out;
  if (type && *type != TaskType::kCustom) {
    std::string why = "is only valid for type custom (this task is ";
    why.append(taskTypeName(*type));
    why.push_back(')');
    out.emplace_back("stages", why);
  }
  if (type == TaskType::kPick) {
    out.emplace_back("place", "is not valid for type pick (use type pick_place to place)");
  }
  return out;
}

constexpr Range kRetries{0.0, 1000.0, false, false};

void parseTask(Parser& p, const YAML::Node& n, const std::vector<ObjectSpec>& objects,
               const TableSpec* table, size_t arm_dof, TaskSpec& task) {
  Fields f(p, n, "task");
  if (!f.isMap()) return;
  task.loc = p.loc(n.Mark());
  const std::optional<TaskType> type = parseTaskType(p, f);
  std::vector<std::string_view> keys = {"type", "target", "approach", "lift", "hold", "retreat",
                                        "retries", "planning_timeout_s"};
  if (!type || *type != TaskType::kPick) keys.push_back("place");
  if (!type || *type == TaskType::kCustom) keys.push_back("stages");
  f.allowOnly(keys, misplacedTaskKeys(type));
  if (type) task.type = *type;
  if (const auto target = f.text("target", kRequired)) {
    task.target = *target;
    checkTarget(p, *f.get("target"), *target, objects);
  }
  parseApproach(p, f, task);
  assign(task.lift, f.number("lift", kPositive));
  assign(task.hold, f.number("hold", kNonNegative));
  assign(task.retreat, f.number("retreat", kPositive));
  if (const auto retries = f.integer("retries", kRetries)) task.retries = static_cast<int>(*retries);
  assign(task.planning_timeout_s, f.number("planning_timeout_s", kPositive));
  const bool place_allowed = !type || *type != TaskType::kPick;
  const std::optional<YAML::Node> place =
      f.get("place", type == TaskType::kPickPlace ? Need::kRequired : Need::kOptional);
  if (place && place_allowed) task.place = parsePlace(p, *place, table);
  const bool custom = !type || *type == TaskType::kCustom;
  const std::optional<YAML::Node> stages =
      f.get("stages", type == TaskType::kCustom ? Need::kRequired : Need::kOptional);
  if (stages && custom) {
    parseStageTree(p, *stages, "task.stages", place.has_value(), arm_dof, task.stages);
  }
}

void parseSuccess(Parser& p, const YAML::Node& n, SuccessSpec& success) {
  Fields f(p, n, "success");
  if (!f.isMap()) return;
  f.allowOnly({"min_lift", "max_slip"});
  assign(success.min_lift, f.number("min_lift", kPositive));
  assign(success.max_slip, f.number("max_slip", kPositive));
}

void parseBudgets(Parser& p, const YAML::Node& n, BudgetSpec& budgets) {
  Fields f(p, n, "budgets");
  if (!f.isMap()) return;
  f.allowOnly({"sim_time_s", "wall_time_s"});
  assign(budgets.sim_time_s, f.number("sim_time_s", kPositive));
  assign(budgets.wall_time_s, f.number("wall_time_s", kPositive));
}

// The seed is a full uint64, beyond the int64 range of Parser::integer.
std::optional<uint64_t> parseSeed(Parser& p, const YAML::Node& n) {
  if (n.IsScalar() && n.Tag() != "!") {
    const std::string& text = n.Scalar();
    uint64_t v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec == std::errc() && end == text.data() + text.size()) return v;
  }
  p.error(n.Mark(), "'seed' must be a non-negative integer, got " + describe(n));
  return std::nullopt;
}

void parseRoot(Parser& p, const YAML::Node& root, Scenario& s) {
  Fields f(p, root, "");
  if (!f.isMap()) return;
  f.allowOnly({"name", "seed", "robot", "gripper", "table", "objects", "cameras", "perception", "task",
               "success", "budgets"});
  s.name = std::filesystem::path(p.file()).stem().string();
  assign(s.name, f.name("name"));
  if (const auto n = f.get("seed")) assign(s.seed, parseSeed(p, *n));
  const size_t errors_before_robot = p.errorCount();
  bool robot_ok = false;
  if (const auto n = f.get("robot", kRequired)) {
    parseRobot(p, *n, s.robot);
    robot_ok = p.errorCount() == errors_before_robot;
  }
  if (const auto n = f.get("gripper")) parseGripper(p, *n, s.gripper);
  bool table_ok = false;
  if (const auto n = f.get("table", kRequired)) table_ok = parseTable(p, *n, s.table);
  if (table_ok && robot_ok) checkBaseAboveTable(p, s.robot, s.table);
  if (const auto n = f.get("objects", kRequired)) {
    parseObjects(p, *n, table_ok ? &s.table : nullptr, s.objects);
  }
  if (const auto n = f.get("cameras")) parseCameras(p, *n, s.cameras);
  if (const auto n = f.get("perception")) {
    Fields pf(p, *n, "perception");
    if (pf.isMap()) {
      pf.allowOnly({"fuse_cameras"});
      assign(s.perception.fuse_cameras, pf.boolean("fuse_cameras"));
    }
  }
  if (const auto n = f.get("task", kRequired)) {
    parseTask(p, *n, s.objects, table_ok ? &s.table : nullptr, s.robot.names.joints.size(), s.task);
  }
  if (const auto n = f.get("success")) parseSuccess(p, *n, s.success);
  if (const auto n = f.get("budgets")) parseBudgets(p, *n, s.budgets);
}

}  // namespace


// The 15 mm is perception::PipelineOptions::min_height_above_plane; the colour test is
// runner::matchTarget's.
std::vector<std::string> targetPerceptionErrors(const Scenario& s) {
  std::vector<std::string> errors;
  const auto error = [&](const SourceLoc& at, const std::string& message) {
    errors.push_back(at.str() + ": error: " + message);
  };
  constexpr double kMinVisibleHeight = 0.025;
  const ObjectSpec* target = nullptr;
  for (const ObjectSpec& o : s.objects) {
    if (o.name == s.task.target && !o.count) target = &o;
  }
  if (target == nullptr) return errors;
  const std::string what = "the target '" + target->name + "'";
  if (target->height.lo() < kMinVisibleHeight) {
    error(target->loc, what + " may be " + std::to_string(int(std::lround(target->height.lo() * 1000))) +
                             " mm tall: perception removes everything within 15 mm of the table top and sees "
                             "an object from 25 mm up");
  }
  const auto rgb = [](const std::array<float, 4>& c) { return Eigen::Vector3d(c[0], c[1], c[2]); };
  for (const ObjectSpec& o : s.objects) {
    if (&o == target) continue;
    const double d = colourDistance(rgb(o.rgba), rgb(target->rgba));
    if (d <= kMaxSameColourDistance) {
      std::ostringstream m;
      m << what << " has nearly the colour of object '" << o.name << "' (colour distance " << std::setprecision(2) << d
        << ", at most " << kMaxSameColourDistance
        << " is the same colour): perception tells the target from the other objects by its colour; give one of "
           "them another 'color'";
      error(target->loc, m.str());
    }
  }
  if (s.cameras.empty()) return errors;
  const CameraSpec& cam = s.cameras.front();
  Eigen::Vector3d eye = Eigen::Vector3d::Zero(), aim = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    eye[i] = 0.5 * (cam.position[i].lo() + cam.position[i].hi());
    if (cam.look_at) aim[i] = 0.5 * ((*cam.look_at)[i].lo() + (*cam.look_at)[i].hi());
  }
  const Eigen::Matrix3d R = cam.look_at ? lookAtRotation(eye, aim) : cam.quaternion->toRotationMatrix();
  const PinholeIntrinsics K = PinholeIntrinsics::fromFovy(cam.width, cam.height, cam.fovy_deg);
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d w(corner & 1 ? target->xy[0].hi() : target->xy[0].lo(),
                            corner & 2 ? target->xy[1].hi() : target->xy[1].lo(),
                            s.table.height + (corner & 4 ? target->height.hi() : 0.0));
    const Eigen::Vector3d c = R.transpose() * (w - eye);
    const double u = K.fx * c.x() / c.z() + K.cx, v = K.fy * c.y() / c.z() + K.cy;
    if (c.z() > cam.near && u >= -0.5 && u <= cam.width - 0.5 && v >= -0.5 && v <= cam.height - 0.5) continue;
    std::ostringstream m;
    m << what << " may stand outside the view of camera '" << cam.name << "' (the first, which episodes look through): "
      << "its position range reaches (" << w.x() << ", " << w.y() << ", " << w.z() << ")";
    if (c.z() > cam.near) {
      m << ", which projects to pixel (" << std::lround(u) << ", " << std::lround(v) << ") of " << cam.width << " x "
        << cam.height;
    } else {
      m << ", behind the camera";
    }
    error(cam.loc, m.str());
    break;
  }
  return errors;
}

Scenario parseScenario(const std::string& yaml_text, const std::string& file_name) {
  Parser p(file_name, yaml_text);
  Scenario s;
  s.file = file_name;
  try {
    parseRoot(p, yaml::loadOneDocument(yaml_text), s);
  } catch (const YAML::ParserException& e) {
    p.error(e.mark, "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    // Safety net: every conversion above is checked, but bad input must never escape as a crash.
    p.error(e.mark, "cannot read the scenario: " + e.msg);
  }
  if (p.errorCount() > 0) throw ScenarioError(p.sortedErrors());
  s.warnings = p.warnings();
  return s;
}

Scenario loadScenario(const std::string& path) {
  constexpr std::uintmax_t kMaxScenarioBytes = 16 << 20;  // scenarios are a few kB
  std::error_code ec;
  // Checked before opening: opening a FIFO without a writer would block.
  if (!std::filesystem::exists(path, ec)) throw ScenarioError({path + ": error: no such scenario file"});
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw ScenarioError({path + ": error: not a regular file (a directory, FIFO or device)"});
  }
  if (std::filesystem::file_size(path, ec) > kMaxScenarioBytes) {
    throw ScenarioError({path + ": error: more than 16 MB; a scenario is a few kB of YAML"});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError({path + ": error: cannot read the scenario file"});
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError({path + ": error: cannot read the scenario file"});
  return parseScenario(text.str(), path);
}


}  // namespace graspsim::sim
