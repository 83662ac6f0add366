#include "sim/scenario.h"

#include "sim/seeds.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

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

namespace {

std::string join(const std::vector<std::string>& parts, std::string_view sep) {
  std::string out;
  for (size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) out += sep;
    out += parts[i];
  }
  return out;
}

std::string join(const std::vector<std::string_view>& parts, std::string_view sep) {
  return join(std::vector<std::string>(parts.begin(), parts.end()), sep);
}

std::string fmtNumber(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// Appends rather than `"'" + s`, which trips GCC 12's false -Wrestrict positive.
std::string keyName(std::string_view path) {
  std::string out(1, '\'');
  out.append(path);
  out.push_back('\'');
  return out;
}

}  // namespace

ScenarioError::ScenarioError(std::vector<std::string> errors)
    : std::runtime_error(join(errors, "\n")), errors_(std::move(errors)) {}

// ---- parsing -------------------------------------------------------------------------------

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// An allowed interval of values, printed in messages as "> 0", "in (0, 100]" etc.
struct Range {
  double min = -kInf;
  double max = kInf;
  bool min_open = false;
  bool max_open = false;

  bool contains(double v) const {
    const bool above = min_open ? v > min : v >= min;
    const bool below = max_open ? v < max : v <= max;
    return above && below;
  }
  std::string str() const {
    if (max == kInf) return (min_open ? "> " : ">= ") + fmtNumber(min);
    return std::string("in ") + (min_open ? "(" : "[") + fmtNumber(min) + ", " + fmtNumber(max) +
           (max_open ? ")" : "]");
  }
};

constexpr Range kAnyValue{};
constexpr Range kPositive{0.0, kInf, true, false};
constexpr Range kNonNegative{0.0, kInf, false, false};
constexpr Range kUnit{0.0, 1.0, false, false};
constexpr Range kFraction{0.0, 1.0, false, true};
constexpr Range kForce{0.0, 100.0, true, false};  // the gripper model's limit
constexpr Range kFieldOfView{0.0, 180.0, true, true};
constexpr Range kPixels{0.0, 65536.0, true, false};  // keeps width/height in an int

enum class Need { kOptional, kRequired };
constexpr Need kRequired = Need::kRequired;

// What a node is, for "got ..." in messages.
std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "null (no value)";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Scalar: return "the scalar '" + n.Scalar() + "'";
    case YAML::NodeType::Undefined: break;
  }
  return "nothing";
}

// A plain (unquoted) finite number; quoted scalars are strings in the schema.
std::optional<double> scalarNumber(const YAML::Node& n) {
  if (!n.IsScalar() || n.Tag() == "!") return std::nullopt;
  double v = 0.0;
  if (!YAML::convert<double>::decode(n, v) || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<int64_t> scalarInteger(const YAML::Node& n) {
  if (!n.IsScalar() || n.Tag() == "!") return std::nullopt;
  const std::string& s = n.Scalar();
  int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

struct Diagnostic {
  int line = 0;
  int column = 0;
  std::string text;
};

// Collects every diagnostic of one file and parses typed values out of nodes.
class Parser {
 public:
  explicit Parser(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  size_t errorCount() const { return errors_.size(); }

  SourceLoc loc(const YAML::Mark& m) const {
    // yaml-cpp marks are 0-based, and null (-1) for nodes without a position.
    return {file_, std::max(1, m.line + 1), std::max(1, m.column + 1)};
  }

  void error(const YAML::Mark& m, const std::string& message) {
    const SourceLoc l = loc(m);
    errors_.push_back({l.line, l.column, l.str() + ": error: " + message});
  }

  // In file order, so that the first message is the first problem a reader meets.
  std::vector<std::string> sortedErrors() const {
    std::vector<Diagnostic> sorted = errors_;
    std::stable_sort(sorted.begin(), sorted.end(), [](const Diagnostic& a, const Diagnostic& b) {
      return std::pair(a.line, a.column) < std::pair(b.line, b.column);
    });
    std::vector<std::string> out;
    for (const Diagnostic& d : sorted) out.push_back(d.text);
    return out;
  }

  std::optional<double> number(const YAML::Node& n, const std::string& path, const Range& r) {
    const std::optional<double> v = scalarNumber(n);
    if (!v) {
      const char* why = n.IsMap() ? " (distributions are not allowed here)" : "";
      error(n.Mark(), keyName(path) + " must be a plain number, got " + describe(n) + why);
      return std::nullopt;
    }
    return checkRange(*v, n, path, r);
  }

  std::optional<int64_t> integer(const YAML::Node& n, const std::string& path, const Range& r) {
    const std::optional<int64_t> v = scalarInteger(n);
    if (!v) {
      error(n.Mark(), keyName(path) + " must be an integer, got " + describe(n));
      return std::nullopt;
    }
    if (!checkRange(static_cast<double>(*v), n, path, r)) return std::nullopt;
    return v;
  }

  std::optional<std::string> text(const YAML::Node& n, const std::string& path) {
    if (!n.IsScalar() || n.Scalar().empty()) {
      error(n.Mark(), keyName(path) + " must be a non-empty string, got " + describe(n));
      return std::nullopt;
    }
    return n.Scalar();
  }

  std::optional<bool> boolean(const YAML::Node& n, const std::string& path) {
    bool v = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
      error(n.Mark(), keyName(path) + " must be true or false, got " + describe(n));
      return std::nullopt;
    }
    return v;
  }

  std::optional<Distribution> distribution(const YAML::Node& n, const std::string& path,
                                           const Range& r);

  // A sequence of exactly N elements, each parsed by parse_one(node, "path[i]").
  template <size_t N, class ParseOne>
  auto elements(const YAML::Node& n, const std::string& path, std::string_view what,
                ParseOne parse_one)
      -> std::optional<std::array<typename decltype(parse_one(n, path))::value_type, N>> {
    if (!n.IsSequence() || n.size() != N) {
      const std::string got = n.IsSequence() ? std::to_string(n.size()) + " elements" : describe(n);
      error(n.Mark(), keyName(path) + " must be a list of " + std::to_string(N) + " " +
                          std::string(what) + ", got " + got);
      return std::nullopt;
    }
    std::array<typename decltype(parse_one(n, path))::value_type, N> out{};
    bool ok = true;
    size_t i = 0;
    for (const YAML::Node& element : n) {
      auto v = parse_one(element, path + "[" + std::to_string(i) + "]");
      if (v) out[i] = *v;
      ok = ok && v.has_value();
      ++i;
    }
    if (!ok) return std::nullopt;
    return out;
  }

 private:
  std::optional<double> checkRange(double v, const YAML::Node& n, const std::string& path,
                                   const Range& r) {
    if (r.contains(v)) return v;
    error(n.Mark(), keyName(path) + " must be " + r.str() + ", got " + fmtNumber(v));
    return std::nullopt;
  }

  std::string file_;
  std::vector<Diagnostic> errors_;
};

// Keys that belong to the schema but not to this map, each with the reason.
using Misplaced = std::vector<std::pair<std::string_view, std::string>>;

// One YAML map of the schema at a key path ("objects[0]"): indexes its keys, reports a
// non-map, duplicate and unknown keys, and parses its values with their full key paths.
class Fields {
 public:
  Fields(Parser& p, const YAML::Node& node, std::string path)
      : p_(p), node_(node), path_(std::move(path)) {
    if (!node.IsMap()) {
      p_.error(node.Mark(), where() + " must be a map, got " + describe(node));
      return;
    }
    is_map_ = true;
    for (const auto& kv : node) index(kv.first, kv.second);
  }

  bool isMap() const { return is_map_; }
  std::string where() const { return path_.empty() ? "the scenario" : keyName(path_); }
  const YAML::Node& node() const { return node_; }
  std::string path(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }

  // Reports every key not in `keys`; returns whether there was none. `context` follows the key
  // in the message (" of connect stage 'plan'").
  bool allowOnly(const std::vector<std::string_view>& keys, const Misplaced& misplaced = {},
                 std::string_view context = {}) {
    bool ok = true;
    for (const Entry& e : entries_) {
      if (std::find(keys.begin(), keys.end(), e.key) != keys.end()) continue;
      ok = false;
      const auto why = std::find_if(misplaced.begin(), misplaced.end(),
                                    [&](const auto& m) { return m.first == e.key; });
      if (why != misplaced.end()) {
        p_.error(e.key_mark, keyName(path(e.key)) + " " + why->second);
      } else {
        std::string message = "unknown key " + keyName(path(e.key));
        message.append(context);
        message.append("; expected one of: ");
        message.append(join(keys, ", "));
        p_.error(e.key_mark, message);
      }
    }
    return ok;
  }

  std::optional<YAML::Node> get(std::string_view key) const {
    for (const Entry& e : entries_) {
      if (e.key == key) return e.value;
    }
    return std::nullopt;
  }

  std::optional<YAML::Node> get(std::string_view key, Need need) {
    std::optional<YAML::Node> n = get(key);
    if (!n && need == Need::kRequired) {
      p_.error(node_.Mark(), "missing required key " + keyName(path(key)));
    }
    return n;
  }

  std::optional<double> number(std::string_view key, const Range& r = kAnyValue,
                               Need need = Need::kOptional) {
    return parse(key, need, [&](const YAML::Node& n, const std::string& path) {
      return p_.number(n, path, r);
    });
  }
  std::optional<int64_t> integer(std::string_view key, const Range& r = kAnyValue,
                                 Need need = Need::kOptional) {
    return parse(key, need, [&](const YAML::Node& n, const std::string& path) {
      return p_.integer(n, path, r);
    });
  }
  std::optional<std::string> text(std::string_view key, Need need = Need::kOptional) {
    return parse(key, need,
                 [&](const YAML::Node& n, const std::string& path) { return p_.text(n, path); });
  }
  std::optional<bool> boolean(std::string_view key) {
    return parse(key, Need::kOptional,
                 [&](const YAML::Node& n, const std::string& path) { return p_.boolean(n, path); });
  }
  std::optional<Distribution> distribution(std::string_view key, const Range& r = kAnyValue,
                                           Need need = Need::kOptional) {
    return parse(key, need, [&](const YAML::Node& n, const std::string& path) {
      return p_.distribution(n, path, r);
    });
  }
  template <size_t N>
  std::optional<std::array<double, N>> numbers(std::string_view key, const Range& r = kAnyValue,
                                               Need need = Need::kOptional) {
    return parse(key, need, [&](const YAML::Node& n, const std::string& path) {
      return p_.elements<N>(n, path, "numbers", [&](const YAML::Node& e, const std::string& ep) {
        return p_.number(e, ep, r);
      });
    });
  }
  template <size_t N>
  std::optional<std::array<int64_t, N>> integers(std::string_view key, const Range& r,
                                                 Need need = Need::kOptional) {
    return parse(key, need, [&](const YAML::Node& n, const std::string& path) {
      return p_.elements<N>(n, path, "integers", [&](const YAML::Node& e, const std::string& ep) {
        return p_.integer(e, ep, r);
      });
    });
  }
  template <size_t N>
  std::optional<std::array<Distribution, N>> distributions(std::string_view key,
                                                           const Range& r = kAnyValue,
                                                           Need need = Need::kOptional) {
    return parse(key, need, [&](const YAML::Node& n, const std::string& path) {
      return p_.elements<N>(
          n, path, "numbers or distributions",
          [&](const YAML::Node& e, const std::string& ep) { return p_.distribution(e, ep, r); });
    });
  }

 private:
  struct Entry {
    std::string key;
    YAML::Mark key_mark;
    YAML::Node value;
  };

  void index(const YAML::Node& key, const YAML::Node& value) {
    if (!key.IsScalar()) {
      p_.error(key.Mark(), where() + " has a key that is not a plain string");
      return;
    }
    if (get(key.Scalar())) {
      p_.error(key.Mark(), "duplicate key " + keyName(path(key.Scalar())));
      return;
    }
    entries_.push_back({key.Scalar(), key.Mark(), value});
  }

  template <class ParseOne>
  auto parse(std::string_view key, Need need, ParseOne parse_one)
      -> decltype(parse_one(YAML::Node(), std::string())) {
    const std::optional<YAML::Node> n = get(key, need);
    if (!n) return std::nullopt;
    return parse_one(*n, path(key));
  }

  Parser& p_;
  YAML::Node node_;
  std::string path_;
  bool is_map_ = false;
  std::vector<Entry> entries_;
};

template <class T>
void assign(T& dst, const std::optional<T>& v) {
  if (v) dst = *v;
}

// Range checks on a distribution apply to its whole support [lo(), hi()].
std::optional<Distribution> checkSupport(Parser& p, const Distribution& d, const YAML::Node& n,
                                         const std::string& path, const Range& r) {
  if (r.contains(d.lo()) && r.contains(d.hi())) return d;
  if (d.kind == Distribution::Kind::kFixed) {
    p.error(n.Mark(), keyName(path) + " must be " + r.str() + ", got " + fmtNumber(d.a));
  } else {
    const char* support = d.kind == Distribution::Kind::kNormal ? " (mean +- 3 sigma)" : "";
    p.error(n.Mark(), keyName(path) + " must be " + r.str() + " over its whole support, got [" +
                          fmtNumber(d.lo()) + ", " + fmtNumber(d.hi()) + "]" + support);
  }
  return std::nullopt;
}

std::optional<Distribution> Parser::distribution(const YAML::Node& n, const std::string& path,
                                                 const Range& r) {
  if (const std::optional<double> v = scalarNumber(n)) {
    Distribution d = Distribution::fixed(*v);
    d.loc = loc(n.Mark());
    return checkSupport(*this, d, n, path, r);
  }
  if (!n.IsMap()) {
    error(n.Mark(), keyName(path) + " must be a number or a distribution, got " + describe(n));
    return std::nullopt;
  }
  Fields f(*this, n, path);
  const bool known_keys_only = f.allowOnly({"uniform", "normal"});
  const std::optional<YAML::Node> uniform = f.get("uniform");
  const std::optional<YAML::Node> normal = f.get("normal");
  if (uniform.has_value() == normal.has_value()) {
    if (known_keys_only) {
      error(n.Mark(), keyName(path) + " must have exactly one of: uniform, normal");
    }
    return std::nullopt;
  }
  const std::string key = uniform ? "uniform" : "normal";
  const auto params = f.numbers<2>(key);
  if (!params) return std::nullopt;
  Distribution d{uniform ? Distribution::Kind::kUniform : Distribution::Kind::kNormal, (*params)[0],
                 (*params)[1], loc(n.Mark())};
  if (uniform && d.a > d.b) {
    error(n.Mark(), keyName(f.path(key)) + " must be [lo, hi] with lo <= hi, got [" +
                        fmtNumber(d.a) + ", " + fmtNumber(d.b) + "]");
    return std::nullopt;
  }
  if (!uniform && d.b < 0.0) {
    error(n.Mark(), keyName(f.path(key)) + " must be [mean, sigma] with sigma >= 0, got sigma " +
                        fmtNumber(d.b));
    return std::nullopt;
  }
  return checkSupport(*this, d, n, path, r);
}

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

void parseRobot(Parser& p, const YAML::Node& n, RobotSpec& robot) {
  Fields f(p, n, "robot");
  if (!f.isMap()) return;
  f.allowOnly({"model", "base", "home"});
  robot.loc = p.loc(n.Mark());
  parseModelPath(p, f, robot);
  if (const std::optional<YAML::Node> base_node = f.get("base")) {
    Fields base(p, *base_node, "robot.base");
    if (base.isMap()) {
      base.allowOnly({"position", "yaw_deg"});
      if (const auto pos = base.numbers<3>("position")) {
        robot.base_position = Eigen::Vector3d((*pos)[0], (*pos)[1], (*pos)[2]);
      }
      assign(robot.base_yaw_deg, base.number("yaw_deg"));
    }
  }
  assign(robot.home, f.numbers<6>("home", kAnyValue, kRequired));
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
  assign(table.size, f.numbers<2>("size", kPositive));
  assign(table.center_xy, f.numbers<2>("center"));
  assign(table.height, f.number("height"));
  return p.errorCount() == errors_before;
}

std::optional<ShapeKind> parseShape(Parser& p, Fields& f) {
  const std::optional<std::string> shape = f.text("shape", kRequired);
  if (!shape) return std::nullopt;
  if (*shape == "cylinder") return ShapeKind::kCylinder;
  if (*shape == "box") return ShapeKind::kBox;
  p.error(f.get("shape")->Mark(),
          keyName(f.path("shape")) + " must be one of: cylinder, box; got '" + *shape + "'");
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
  // Shape unknown: accept the keys of every shape rather than guess which ones are wrong.
  return {"name", "shape",    "radius",   "height",  "size", "mass",
          "friction", "position", "yaw_deg", "color", "count"};
}

Misplaced misplacedShapeKeys(std::optional<ShapeKind> shape) {
  if (shape == ShapeKind::kCylinder) {
    return {{"size",
             "is only valid for shape box (this object is a cylinder: give radius and "
             "height)"}};
  }
  if (shape == ShapeKind::kBox) {
    return {{"radius", "is only valid for shape cylinder (this object is a box: give size)"},
            {"height", "is only valid for shape cylinder (a box's height is size[2])"}};
  }
  return {};
}

void parseObjectSize(Fields& f, std::optional<ShapeKind> shape, ObjectSpec& o) {
  if (shape == ShapeKind::kCylinder) {
    assign(o.radius, f.distribution("radius", kPositive, kRequired));
    assign(o.height, f.distribution("height", kPositive, kRequired));
  } else if (shape == ShapeKind::kBox) {
    if (const auto size = f.distributions<3>("size", kPositive, kRequired)) {
      o.size_xy = {(*size)[0], (*size)[1]};
      o.height = (*size)[2];
    }
  }
}

// The largest footprint radius over the support: a box's is its half-diagonal.
double maxFootprintRadius(const ObjectSpec& o) {
  if (o.shape == ShapeKind::kCylinder) return o.radius.hi();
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
  assign(o.name, f.text("name", kRequired));
  const std::optional<ShapeKind> shape = parseShape(p, f);
  f.allowOnly(objectKeys(shape), misplacedShapeKeys(shape));
  if (shape) o.shape = *shape;
  parseObjectSize(f, shape, o);
  assign(o.mass, f.distribution("mass", kPositive, kRequired));
  o.friction = Distribution::fixed(1.0);
  assign(o.friction, f.distribution("friction", kPositive));
  assign(o.xy, f.distributions<2>("position", kAnyValue, kRequired));
  assign(o.yaw_deg, f.distribution("yaw_deg"));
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
  assign(c.name, f.text("name", kRequired));
  if (const auto res = f.integers<2>("resolution", kPixels, kRequired)) {
    c.width = static_cast<int>((*res)[0]);
    c.height = static_cast<int>((*res)[1]);
  }
  assign(c.fovy_deg, f.number("fovy_deg", kFieldOfView, kRequired));
  const auto position = f.distributions<3>("position", kAnyValue, kRequired);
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
  p.error(n.Mark(),
          "'task.target' names no object: '" + target + "'; objects are: " + join(names, ", "));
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
  assign(place.yaw_deg, f.distribution("yaw_deg"));
  assign(place.tolerance, f.number("tolerance", kPositive));
  assign(place.max_tilt_deg, f.number("max_tilt_deg", kTiltDeg));
  return place;
}

// ---- custom stage trees: the schema --------------------------------------------------------

enum class PropKind {
  kNumber,    // a plain number in `range`
  kInteger,   // an integer in `range`
  kChoice,    // one of `choices`
  kNumbers,   // a list of exactly `count` numbers
  kEntity,    // one planning-scene entity
  kEntities,  // a list of exactly `count` different entities
  kWidth,     // open | close | a number in `range` (m)
};

struct PropRule {
  std::string_view key;
  PropKind kind = PropKind::kNumber;
  Range range = kAnyValue;
  std::vector<std::string_view> choices = {};
  size_t count = 0;
  bool required = false;
  bool nonzero = false;         // kNumbers: not all zero
  std::string_view at_least{};  // kNumber: not less than this other property of the stage
};

struct StageRule {
  std::string_view type;
  std::vector<PropRule> props = {};
  std::vector<std::string_view> exactly_one = {};  // exactly one of these keys must be given
  size_t min_children = 0;
  size_t max_children = 0;                         // 0: no `children` key at all
  std::vector<std::string_view> child_types = {};  // empty: any
  bool needs_place = false;                        // task.place must be given
};

constexpr size_t kUnbounded = std::numeric_limits<size_t>::max();
constexpr Range kAtLeastOne{1.0, kInf, false, false};
constexpr Range kGripperWidth{0.0, 0.085, false, false};  // the gripper model's stroke, m

// Properties every stage may have, besides `type`.
const std::vector<PropRule>& commonStageProps() {
  static const std::vector<PropRule> props = {
      {.key = "max_solutions", .kind = PropKind::kInteger, .range = kAtLeastOne},
      {.key = "timeout_s", .kind = PropKind::kNumber, .range = kPositive},
  };
  return props;
}

// The one table of stage types and their properties (documented at StageSpec in the header).
const std::vector<StageRule>& stageSchema() {
  const PropRule joints{.key = "joints", .kind = PropKind::kNumbers, .count = 6};
  const PropRule named{.key = "named", .kind = PropKind::kChoice, .choices = {"home"}};
  static const std::vector<StageRule> schema = {
      {.type = "serial", .min_children = 1, .max_children = kUnbounded},
      {.type = "alternatives", .min_children = 1, .max_children = kUnbounded},
      {.type = "fallbacks", .min_children = 1, .max_children = kUnbounded},
      {.type = "current_state"},
      {.type = "fixed_state", .props = {joints, named}, .exactly_one = {"joints", "named"}},
      {.type = "gripper",
       .props = {{.key = "width", .kind = PropKind::kWidth, .range = kGripperWidth,
                  .required = true}}},
      {.type = "connect",
       .props = {{.key = "planner",
                  .kind = PropKind::kChoice,
                  .choices = {"RRTConnect", "RRTstar", "PRM", "BiTRRT", "KPIECE1"}},
                 {.key = "time_budget_s", .kind = PropKind::kNumber, .range = kPositive}}},
      {.type = "move_to",
       .props = {joints, named, {.key = "position", .kind = PropKind::kNumbers, .count = 3}},
       .exactly_one = {"joints", "named", "position"}},
      {.type = "move_relative",
       .props = {{.key = "direction",
                  .kind = PropKind::kNumbers,
                  .count = 3,
                  .required = true,
                  .nonzero = true},
                 {.key = "frame", .kind = PropKind::kChoice, .choices = {"world", "tcp"}},
                 {.key = "min_distance", .kind = PropKind::kNumber, .range = kPositive,
                  .required = true},
                 {.key = "max_distance", .kind = PropKind::kNumber, .range = kPositive,
                  .required = true, .at_least = "min_distance"}}},
      {.type = "compute_ik",
       .props = {{.key = "max_ik_solutions", .kind = PropKind::kInteger, .range = kAtLeastOne}},
       .min_children = 1,
       .max_children = 1,
       .child_types = {"generate_grasps", "generate_place_pose"}},
      {.type = "generate_grasps",
       .props = {{.key = "max_candidates", .kind = PropKind::kInteger, .range = kAtLeastOne},
                 {.key = "min_score", .kind = PropKind::kNumber, .range = kUnit}}},
      {.type = "generate_place_pose", .needs_place = true},
      {.type = "modify_planning_scene",
       .props = {{.key = "attach", .kind = PropKind::kEntity},
                 {.key = "detach", .kind = PropKind::kEntity},
                 {.key = "allow", .kind = PropKind::kEntities, .count = 2},
                 {.key = "forbid", .kind = PropKind::kEntities, .count = 2}},
       .exactly_one = {"attach", "detach", "allow", "forbid"}},
  };
  return schema;
}

const StageRule* findStageRule(std::string_view type) {
  for (const StageRule& r : stageSchema()) {
    if (r.type == type) return &r;
  }
  return nullptr;
}

std::vector<std::string_view> stageTypeNames() {
  std::vector<std::string_view> names;
  for (const StageRule& r : stageSchema()) names.push_back(r.type);
  return names;
}

std::vector<std::string_view> typesWithChildren() {
  std::vector<std::string_view> names;
  for (const StageRule& r : stageSchema()) {
    if (r.max_children > 0) names.push_back(r.type);
  }
  return names;
}

// ---- custom stage trees: parsing -----------------------------------------------------------

// Parses task.stages against the schema; knows the entities and whether task.place exists.
class StageParser {
 public:
  StageParser(Parser& p, std::vector<std::string> entities, bool has_place)
      : p_(p), entities_(std::move(entities)), has_place_(has_place) {}

  // A non-empty list of stages at `path` ("task.stages").
  void list(const YAML::Node& n, const std::string& path, std::vector<StageSpec>& out) {
    if (!n.IsSequence() || n.size() == 0) {
      const std::string got = n.IsSequence() ? "an empty list" : describe(n);
      p_.error(n.Mark(), keyName(path) + " must be a non-empty list of stages, got " + got);
      return;
    }
    for (const YAML::Node& element : n) {
      StageSpec& s = out.emplace_back();
      stage(element, path + "[" + std::to_string(out.size() - 1) + "]", s);
    }
  }

 private:
  // " of move_relative stage 'approach'"
  static std::string ofStage(const StageSpec& s) {
    std::string out = " of ";
    out.append(s.type);
    out.append(" stage '");
    out.append(s.name);
    out.push_back('\'');
    return out;
  }

  void stage(const YAML::Node& n, const std::string& path, StageSpec& s) {
    Fields f(p_, n, path);
    if (!f.isMap()) return;
    s.loc = p_.loc(n.Mark());
    const std::optional<std::string> type = f.text("type", kRequired);
    const std::optional<std::string> name = f.text("name");
    if (type) s.type = *type;
    s.name = name ? *name : s.type;
    const StageRule* rule = type ? findStageRule(*type) : nullptr;
    if (type && !rule) {
      std::string message = "unknown stage type '" + *type + "' in ";
      message.append(keyName(f.path("type")));
      message.append("; expected one of: ");
      message.append(join(stageTypeNames(), ", "));
      p_.error(f.get("type")->Mark(), message);
    }
    if (!rule) {
      // Unknown type: its keys cannot be checked, but children can.
      if (const auto children = f.get("children")) list(*children, f.path("children"), s.children);
      return;
    }
    checkKeys(f, *rule, s);
    for (const PropRule& prop : commonStageProps()) property(f, prop, s);
    for (const PropRule& prop : rule->props) {
      if (prop.required && !f.get(prop.key)) {
        p_.error(n.Mark(), "missing required key " + keyName(f.path(prop.key)) + ofStage(s));
      }
      property(f, prop, s);
    }
    checkExactlyOne(f, *rule, s);
    checkAtLeast(f, *rule, s);
    if (rule->needs_place && !has_place_) {
      p_.error(n.Mark(), keyName(path) + ": a " + s.type +
                             " stage needs 'task.place', which is not given");
    }
    if (rule->max_children > 0) children(f, *rule, s);
  }

  void checkKeys(Fields& f, const StageRule& rule, const StageSpec& s) {
    std::vector<std::string_view> keys = {"type", "name"};
    for (const PropRule& prop : commonStageProps()) keys.push_back(prop.key);
    for (const PropRule& prop : rule.props) keys.push_back(prop.key);
    Misplaced misplaced;
    if (rule.max_children > 0) {
      keys.push_back("children");
    } else {
      std::string why = "is not allowed: a ";
      why.append(rule.type);
      why.append(" stage has no children (only ");
      why.append(join(typesWithChildren(), ", "));
      why.append(" have)");
      misplaced.emplace_back("children", why);
    }
    f.allowOnly(keys, misplaced, ofStage(s));
  }

  void checkExactlyOne(Fields& f, const StageRule& rule, const StageSpec& s) {
    if (rule.exactly_one.empty()) return;
    std::vector<std::string_view> given;
    for (std::string_view key : rule.exactly_one) {
      if (f.get(key)) given.push_back(key);
    }
    if (given.size() == 1) return;
    std::string message = f.where() + " (" + s.type + " stage '" + s.name +
                          "') must give exactly one of: " + join(rule.exactly_one, ", ");
    message.append("; got ");
    message.append(given.empty() ? std::string("none") : join(given, ", "));
    p_.error(f.node().Mark(), message);
  }

  void checkAtLeast(Fields& f, const StageRule& rule, const StageSpec& s) {
    for (const PropRule& prop : rule.props) {
      if (prop.at_least.empty()) continue;
      const auto v = s.number(std::string(prop.key));
      const auto floor = s.number(std::string(prop.at_least));
      if (!v || !floor || *v >= *floor) continue;
      std::string message = keyName(f.path(prop.key)) + " must be >= ";
      message.append(prop.at_least);
      message.append(", got " + fmtNumber(*v) + " < " + fmtNumber(*floor));
      p_.error(f.get(prop.key)->Mark(), message);
    }
  }

  void children(Fields& f, const StageRule& rule, StageSpec& s) {
    const std::optional<YAML::Node> n = f.get("children");
    if (!n) {
      p_.error(f.node().Mark(), "missing required key " + keyName(f.path("children")) + ofStage(s));
      return;
    }
    const std::string path = f.path("children");
    list(*n, path, s.children);
    if (!n->IsSequence() || n->size() == 0) return;
    if (s.children.size() > rule.max_children) {
      std::string message = keyName(path) + ofStage(s) + " must hold exactly " +
                            std::to_string(rule.max_children) + " stage";
      message.append(rule.max_children == 1 ? "" : "s");
      message.append(", got " + std::to_string(s.children.size()));
      p_.error(n->Mark(), message);
    }
    if (rule.child_types.empty()) return;
    for (size_t i = 0; i < s.children.size(); ++i) {
      const StageSpec& child = s.children[i];
      if (child.type.empty() || !findStageRule(child.type) ||
          std::find(rule.child_types.begin(), rule.child_types.end(), child.type) !=
              rule.child_types.end()) {
        continue;  // fine, or already reported
      }
      std::string message = keyName(path + "[" + std::to_string(i) + "].type") + " is " +
                            child.type + "; the child of a " + s.type + " stage must be one of: ";
      message.append(join(rule.child_types, ", "));
      p_.error((*n)[i]["type"].Mark(), message);
    }
  }

  void property(Fields& f, const PropRule& prop, StageSpec& s) {
    const std::optional<YAML::Node> n = f.get(prop.key);
    if (!n) return;
    const std::string path = f.path(prop.key);
    std::optional<StageProperty> v = value(*n, path, prop);
    if (!v) return;
    v->loc = p_.loc(n->Mark());
    s.properties[std::string(prop.key)] = std::move(*v);
  }

  std::optional<StageProperty> value(const YAML::Node& n, const std::string& path,
                                     const PropRule& prop) {
    switch (prop.kind) {
      case PropKind::kNumber:
        if (const auto v = p_.number(n, path, prop.range)) return StageProperty{*v, {}};
        return std::nullopt;
      case PropKind::kInteger:
        if (const auto v = p_.integer(n, path, prop.range)) {
          return StageProperty{static_cast<double>(*v), {}};
        }
        return std::nullopt;
      case PropKind::kChoice:
        if (const auto v = choice(n, path, prop.choices)) return StageProperty{*v, {}};
        return std::nullopt;
      case PropKind::kNumbers:
        if (auto v = numbers(n, path, prop)) return StageProperty{std::move(*v), {}};
        return std::nullopt;
      case PropKind::kEntity:
        if (auto v = entity(n, path)) return StageProperty{std::move(*v), {}};
        return std::nullopt;
      case PropKind::kEntities:
        if (auto v = entityList(n, path, prop.count)) return StageProperty{std::move(*v), {}};
        return std::nullopt;
      case PropKind::kWidth:
        return width(n, path, prop.range);
    }
    return std::nullopt;
  }

  std::optional<std::string> choice(const YAML::Node& n, const std::string& path,
                                    const std::vector<std::string_view>& choices) {
    const std::optional<std::string> v = p_.text(n, path);
    if (!v) return std::nullopt;
    if (std::find(choices.begin(), choices.end(), *v) != choices.end()) return v;
    p_.error(n.Mark(), keyName(path) + " must be one of: " + join(choices, ", ") + "; got '" + *v +
                           "'");
    return std::nullopt;
  }

  std::optional<std::vector<double>> numbers(const YAML::Node& n, const std::string& path,
                                             const PropRule& prop) {
    if (!n.IsSequence() || n.size() != prop.count) {
      const std::string got = n.IsSequence() ? std::to_string(n.size()) + " elements" : describe(n);
      p_.error(n.Mark(), keyName(path) + " must be a list of " + std::to_string(prop.count) +
                             " numbers, got " + got);
      return std::nullopt;
    }
    std::vector<double> out;
    bool ok = true;
    for (const YAML::Node& e : n) {
      const auto v = p_.number(e, path + "[" + std::to_string(out.size()) + "]", kAnyValue);
      out.push_back(v.value_or(0.0));
      ok = ok && v.has_value();
    }
    if (!ok) return std::nullopt;
    if (prop.nonzero && std::all_of(out.begin(), out.end(), [](double x) { return x == 0.0; })) {
      p_.error(n.Mark(), keyName(path) + " must not be all zero");
      return std::nullopt;
    }
    return out;
  }

  std::optional<std::string> entity(const YAML::Node& n, const std::string& path) {
    const std::optional<std::string> v = p_.text(n, path);
    if (!v) return std::nullopt;
    if (std::find(entities_.begin(), entities_.end(), *v) != entities_.end()) return v;
    p_.error(n.Mark(), keyName(path) + " names no entity: '" + *v +
                           "'; expected one of: " + join(entities_, ", "));
    return std::nullopt;
  }

  std::optional<std::vector<std::string>> entityList(const YAML::Node& n, const std::string& path,
                                                     size_t count) {
    if (!n.IsSequence() || n.size() != count) {
      const std::string got = n.IsSequence() ? std::to_string(n.size()) + " elements" : describe(n);
      p_.error(n.Mark(), keyName(path) + " must be a list of " + std::to_string(count) +
                             " entities, got " + got);
      return std::nullopt;
    }
    std::vector<std::string> out;
    bool ok = true;
    for (const YAML::Node& e : n) {
      auto v = entity(e, path + "[" + std::to_string(out.size()) + "]");
      out.push_back(v.value_or(""));
      ok = ok && v.has_value();
    }
    if (!ok) return std::nullopt;
    if (count == 2 && out[0] == out[1]) {
      p_.error(n.Mark(), keyName(path) + " must name two different entities, got '" + out[0] +
                             "' twice");
      return std::nullopt;
    }
    return out;
  }

  std::optional<StageProperty> width(const YAML::Node& n, const std::string& path,
                                     const Range& r) {
    if (n.IsScalar() && (n.Scalar() == "open" || n.Scalar() == "close")) {
      return StageProperty{n.Scalar(), {}};
    }
    if (const auto v = scalarNumber(n); v && r.contains(*v)) return StageProperty{*v, {}};
    std::string message = keyName(path) + ": expected open, close or a width " + r.str() +
                          " m, got " + describe(n);
    p_.error(n.Mark(), message);
    return std::nullopt;
  }

  Parser& p_;
  std::vector<std::string> entities_;
  bool has_place_;
};

// Entities a modify_planning_scene stage may name: the fixed ones, then every object.
std::vector<std::string> planningEntities(const std::vector<ObjectSpec>& objects) {
  std::vector<std::string> out = {"target", "table", "fingers", "gripper", "robot"};
  for (const ObjectSpec& o : objects) {
    // A counted object's base name stands for all of its copies.
    if (!o.name.empty()) out.push_back(o.name);
  }
  return out;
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
               const TableSpec* table, TaskSpec& task) {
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
    StageParser(p, planningEntities(objects), place.has_value())
        .list(*stages, "task.stages", task.stages);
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
  f.allowOnly({"name", "seed", "robot", "gripper", "table", "objects", "cameras", "task", "success",
               "budgets"});
  s.name = std::filesystem::path(p.file()).stem().string();
  assign(s.name, f.text("name"));
  if (const auto n = f.get("seed")) assign(s.seed, parseSeed(p, *n));
  if (const auto n = f.get("robot", kRequired)) parseRobot(p, *n, s.robot);
  if (const auto n = f.get("gripper")) parseGripper(p, *n, s.gripper);
  bool table_ok = false;
  if (const auto n = f.get("table", kRequired)) table_ok = parseTable(p, *n, s.table);
  if (const auto n = f.get("objects", kRequired)) {
    parseObjects(p, *n, table_ok ? &s.table : nullptr, s.objects);
  }
  if (const auto n = f.get("cameras")) parseCameras(p, *n, s.cameras);
  if (const auto n = f.get("task", kRequired)) {
    parseTask(p, *n, s.objects, table_ok ? &s.table : nullptr, s.task);
  }
  if (const auto n = f.get("success")) parseSuccess(p, *n, s.success);
  if (const auto n = f.get("budgets")) parseBudgets(p, *n, s.budgets);
}

}  // namespace

Scenario parseScenario(const std::string& yaml_text, const std::string& file_name) {
  Parser p(file_name);
  Scenario s;
  s.file = file_name;
  try {
    parseRoot(p, YAML::Load(yaml_text), s);
  } catch (const YAML::ParserException& e) {
    p.error(e.mark, "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    // Safety net: every conversion above is checked, but bad input must never escape as a crash.
    p.error(e.mark, "cannot read the scenario: " + e.msg);
  }
  if (p.errorCount() > 0) throw ScenarioError(p.sortedErrors());
  return s;
}

Scenario loadScenario(const std::string& path) {
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  if (!std::filesystem::is_regular_file(path, ec) || !in) {
    throw ScenarioError({path + ": error: cannot read the scenario file"});
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError({path + ": error: cannot read the scenario file"});
  return parseScenario(text.str(), path);
}

// ---- sampling ------------------------------------------------------------------------------

int SceneInstance::targetIndex() const {
  if (!scenario) return -1;
  for (size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].name == scenario->task.target) return static_cast<int>(i);
  }
  return -1;
}

namespace {

constexpr int kPlacementTries = 1000;
constexpr double kMinGap = 0.005;  // between footprints, m: objects must not touch at start

std::mt19937_64 seededRng(uint64_t seed) { return std::mt19937_64(deriveSeed(seed, SeedStream::kSceneSample, 0)); }

// Draws within the support validated at load: a normal is truncated to mean +- 3 sigma by
// redrawing. A degenerate distribution consumes no random numbers.
double draw(const Distribution& d, std::mt19937_64& rng) {
  if (d.kind == Distribution::Kind::kFixed || d.lo() == d.hi()) return d.a;
  for (int i = 0; i < 100; ++i) {
    const double v = d.sample(rng);
    if (v >= d.lo() && v <= d.hi()) return v;
  }
  return d.a;  // unreachable in practice: 100 draws outside 3 sigma
}

// Draws an object's shape and material; the order is documented at sample() in the header.
ObjectInstance drawObjectShape(const ObjectSpec& spec, std::mt19937_64& rng) {
  ObjectInstance o;
  o.name = spec.name;
  o.shape = spec.shape;
  o.rgba = spec.rgba;
  if (spec.shape == ShapeKind::kCylinder) {
    o.radius = draw(spec.radius, rng);
    o.height = draw(spec.height, rng);
  } else {
    const double x = draw(spec.size_xy[0], rng), y = draw(spec.size_xy[1], rng);
    o.height = draw(spec.height, rng);
    o.size = Eigen::Vector3d(x, y, o.height);
  }
  o.mass = draw(spec.mass, rng);
  o.friction = draw(spec.friction, rng);
  return o;
}

double footprintRadius(const ObjectInstance& o) {
  if (o.shape == ShapeKind::kCylinder) return o.radius;
  return 0.5 * std::hypot(o.size.x(), o.size.y());
}

struct Footprint {
  Eigen::Vector2d centre;
  double radius;
};

bool onTable(const TableSpec& t, const Footprint& f) {
  return std::abs(f.centre.x() - t.center_xy[0]) + f.radius <= t.size[0] / 2 &&
         std::abs(f.centre.y() - t.center_xy[1]) + f.radius <= t.size[1] / 2;
}

bool clearOf(const std::vector<Footprint>& placed, const Footprint& f) {
  return std::all_of(placed.begin(), placed.end(), [&](const Footprint& other) {
    return (other.centre - f.centre).norm() >= other.radius + f.radius + kMinGap;
  });
}

Footprint placeOnTable(const Scenario& s, const ObjectSpec& spec, const std::string& name,
                       double radius, const std::vector<Footprint>& placed,
                       std::mt19937_64& rng) {
  for (int i = 0; i < kPlacementTries; ++i) {
    // y before x: the order in which GCC evaluated the arguments of the former
    // Vector2d(draw(x), draw(y)), kept explicit so that instances do not change.
    const double y = draw(spec.xy[1], rng);
    const double x = draw(spec.xy[0], rng);
    const Footprint f{Eigen::Vector2d(x, y), radius};
    if (onTable(s.table, f) && clearOf(placed, f)) return f;
  }
  std::string message = s.file + ": cannot place object '";
  message.append(name);
  message.append("' on the table clear of the others after " + std::to_string(kPlacementTries) +
                 " tries");
  throw SampleError(message);
}

Eigen::Isometry3d uprightPose(const Footprint& f, double table_height, double height,
                              double yaw_deg) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(Eigen::Vector3d(f.centre.x(), f.centre.y(), table_height + height / 2));
  X.rotate(Eigen::AngleAxisd(yaw_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()));
  return X;
}

Eigen::Vector3d drawPoint(const std::array<Distribution, 3>& p, std::mt19937_64& rng) {
  const double x = draw(p[0], rng), y = draw(p[1], rng), z = draw(p[2], rng);
  return {x, y, z};
}

}  // namespace

// Optical frame looking from eye at target: z forward, x = z cross world-up (image right),
// y = z cross x (image down), so world up is image up. Looking straight down or up there is
// no horizon; world +x is then taken as image up.
Eigen::Matrix3d lookAtRotation(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (z.cross(up).norm() < 1e-6) up = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d x = z.cross(up).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

namespace {

CameraInstance drawCamera(const Scenario& s, const CameraSpec& spec, std::mt19937_64& rng) {
  CameraInstance c;
  c.name = spec.name;
  c.width = spec.width;
  c.height = spec.height;
  c.fovy_deg = spec.fovy_deg;
  c.near = spec.near;
  c.far = spec.far;
  c.shadows = spec.shadows;
  c.noise = spec.noise;
  const Eigen::Vector3d eye = drawPoint(spec.position, rng);
  c.X_WC.translation() = eye;
  if (spec.quaternion) {
    c.X_WC.linear() = spec.quaternion->toRotationMatrix();
  } else if (spec.look_at) {
    const Eigen::Vector3d target = drawPoint(*spec.look_at, rng);
    if ((target - eye).norm() < 1e-9) {
      throw SampleError(s.file + ": camera '" + spec.name + "' looks at its own position");
    }
    c.X_WC.linear() = lookAtRotation(eye, target);
  }
  return c;
}

// The number of copies of an object: first draw for a counted object, none for lo == hi.
int drawCount(const ObjectSpec& spec, std::mt19937_64& rng) {
  if (!spec.count) return 1;
  const auto [lo, hi] = *spec.count;
  if (lo >= hi) return lo;
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

}  // namespace

// Draw order (documented at sample() in the header): each object in file order
// (its count, then per copy see drawObjectShape, y, x per try, yaw); each camera in file order
// (position x, y, z, then look_at x, y, z).
SceneInstance sample(const Scenario& scenario, uint64_t seed) {
  std::mt19937_64 rng = seededRng(seed);
  SceneInstance inst;
  inst.scenario = &scenario;
  inst.seed = seed;
  std::vector<Footprint> placed;
  for (size_t i = 0; i < scenario.objects.size(); ++i) {
    const ObjectSpec& spec = scenario.objects[i];
    const int copies = drawCount(spec, rng);
    for (int k = 1; k <= copies; ++k) {
      ObjectInstance o = drawObjectShape(spec, rng);
      o.spec = static_cast<int>(i);
      if (spec.count) o.name = spec.name + "_" + std::to_string(k);
      const Footprint f = placeOnTable(scenario, spec, o.name, footprintRadius(o), placed, rng);
      placed.push_back(f);
      o.X_WO = uprightPose(f, scenario.table.height, o.height, draw(spec.yaw_deg, rng));
      inst.objects.push_back(std::move(o));
    }
  }
  for (const CameraSpec& spec : scenario.cameras) {
    inst.cameras.push_back(drawCamera(scenario, spec, rng));
  }
  return inst;
}

}  // namespace graspsim::sim
