// The table and objects sections: shapes, mesh objects (read and measured here), sizes, counts
// and their copies' names, each object on the table.
#include "scenario/parse_sections.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scenario/object_mesh.h"

namespace graspsim::scenario {

using namespace common::yaml;
using namespace common;  // the value ranges

namespace {

std::optional<ShapeKind> parseShape(Parser& p, Fields& f) {
  const std::optional<std::string> shape = f.text("shape", kRequired);
  if (!shape) return std::nullopt;
  if (const std::optional<ShapeKind> kind = valueOf(kShapeNames, *shape)) return kind;
  p.error(f.get("shape")->Mark(),
          keyName(f.path("shape")) + " must be one of: " + namesOf(kShapeNames) + "; got '" + *shape + "'");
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

}  // namespace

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

double maxFootprintRadius(const ObjectSpec& o) {
  if (o.shape == ShapeKind::kCylinder) return o.radius.hi();
  if (o.shape == ShapeKind::kMesh) return o.mesh ? o.mesh->radial_extent * o.scale.hi() : 0.0;
  return 0.5 * std::hypot(o.size_xy[0].hi(), o.size_xy[1].hi());
}

}  // namespace graspsim::scenario
