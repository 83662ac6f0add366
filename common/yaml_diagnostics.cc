#include "common/yaml_diagnostics.h"

#include <yaml-cpp/eventhandler.h>

#include <charconv>
#include <cmath>
#include <sstream>

namespace graspsim::common::yaml {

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

}  // namespace graspsim::common::yaml

namespace graspsim::common {

std::string Range::str() const {
  using yaml::fmtNumber;
  if (max == kInf) return (min_open ? "> " : ">= ") + fmtNumber(min);
  return std::string("in ") + (min_open ? "(" : "[") + fmtNumber(min) + ", " + fmtNumber(max) + (max_open ? ")" : "]");
}

}  // namespace graspsim::common

namespace graspsim::common::yaml {

namespace {

// Sees only where each document starts.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> marks;
  void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

YAML::Node loadOneDocument(const std::string& text) {
  // Two documents at most: yaml-cpp 0.7 starts an empty document at a token that no node can
  // start with (a ',' outside [ ] or { }, after a tag, a closed flow or a dedent) and does not
  // consume it, so YAML::LoadAll never ends on such text (yaml-cpp issues 1040 and 1319; found
  // by fuzz/scenario_fuzz in four forms).
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  for (int documents = 0; documents < 2 && parser.HandleNextDocument(starts);) ++documents;
  if (starts.marks.size() > 1) {
    const YAML::Mark& m = starts.marks[1];
    const std::size_t at = std::min(text.size(), m.pos >= 0 ? static_cast<std::size_t>(m.pos) : text.size());
    if (text.compare(at, 3, "---") == 0) {
      throw YAML::ParserException(m, "a second YAML document ('---'); one file is one document");
    }
    if (at < text.size() && text[at] == ',') {
      throw YAML::ParserException(m, "a ',' outside [ ] or { }, where no value can start");
    }
    throw YAML::ParserException(m, "text after the end of the document");
  }
  return YAML::Load(text);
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

}  // namespace graspsim::common::yaml
