#include "sim/yaml_diagnostics.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace graspsim::sim::yaml {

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

}  // namespace graspsim::sim::yaml

namespace graspsim::sim {

std::string Range::str() const {
  using yaml::fmtNumber;
  if (max == kInf) return (min_open ? "> " : ">= ") + fmtNumber(min);
  return std::string("in ") + (min_open ? "(" : "[") + fmtNumber(min) + ", " + fmtNumber(max) + (max_open ? ")" : "]");
}

}  // namespace graspsim::sim

namespace graspsim::sim::yaml {

std::optional<std::pair<int, int>> yamlCppHazard(std::string_view text) {
  int line = 1, column = 0, depth = 0;  // depth: open flow collections ([ {) outside strings
  bool line_start = true;               // only blanks so far on this line
  bool after_flow = false;              // only blanks since a ] or } that closed the last flow
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    ++column;
    if (c == '\n') {
      ++line;
      column = 0;
      line_start = true;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') continue;
    const bool first = line_start;
    line_start = false;
    if (depth == 0 && c == ',' && (first || after_flow)) return std::pair{line, column};
    after_flow = false;
    if (first && (text.substr(i, 3) == "---" || text.substr(i, 3) == "...")) depth = 0;  // a new document
    if (c == '#' && (first || text[i - 1] == ' ' || text[i - 1] == '\t')) {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;  // a comment
    } else if (c == '"' || c == '\'') {
      for (++i; i < text.size(); ++i) {  // a quoted string, which may span lines
        if (text[i] == '\n') {
          ++line;
          column = 0;
        } else {
          ++column;
        }
        if (c == '"' && text[i] == '\\') {
          ++i;
          ++column;
        } else if (text[i] == c) {
          if (c == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
            ++i;
            ++column;
          } else {
            break;
          }
        }
      }
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if ((c == ']' || c == '}') && depth > 0) {
      after_flow = --depth == 0;
    }
  }
  return std::nullopt;
}

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
      return "null (no value)";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar: {
      // An error quotes a long value's start, not megabytes of it.
      constexpr std::size_t kQuoted = 60;
      const std::string& v = n.Scalar();
      if (v.size() <= kQuoted) return "the scalar '" + v + "'";
      return "the scalar '" + v.substr(0, kQuoted) + "...' (" + std::to_string(v.size()) + " characters)";
    }
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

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

// Range checks on a distribution apply to its whole support [lo(), hi()].
std::optional<Distribution> checkSupport(Parser& p, const Distribution& d, const YAML::Node& n, const std::string& path,
                                         const Range& r) {
  if (r.contains(d.lo()) && r.contains(d.hi())) return d;
  if (d.kind == Distribution::Kind::kFixed) {
    p.error(n.Mark(), keyName(path) + " must be " + r.str() + ", got " + fmtNumber(d.a));
  } else {
    const char* support = d.kind == Distribution::Kind::kNormal ? " (mean +- 3 sigma)" : "";
    p.error(n.Mark(), keyName(path) + " must be " + r.str() + " over its whole support, got [" + fmtNumber(d.lo()) +
                          ", " + fmtNumber(d.hi()) + "]" + support);
  }
  return std::nullopt;
}

std::optional<Distribution> Parser::distribution(const YAML::Node& n, const std::string& path, const Range& r) {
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
  Distribution d{uniform ? Distribution::Kind::kUniform : Distribution::Kind::kNormal, (*params)[0], (*params)[1],
                 loc(n.Mark())};
  if (uniform && d.a > d.b) {
    error(n.Mark(), keyName(f.path(key)) + " must be [lo, hi] with lo <= hi, got [" + fmtNumber(d.a) + ", " +
                        fmtNumber(d.b) + "]");
    return std::nullopt;
  }
  if (!uniform && d.b < 0.0) {
    error(n.Mark(), keyName(f.path(key)) + " must be [mean, sigma] with sigma >= 0, got sigma " + fmtNumber(d.b));
    return std::nullopt;
  }
  return checkSupport(*this, d, n, path, r);
}

}  // namespace graspsim::sim::yaml
