// The YAML diagnostics layer of the scenario parser and of the batch's suites: a Parser that
// collects every error of one file as "file:line:column: error: message", and Fields, one YAML
// map of the schema at a key path, which reports non-maps, duplicate, unknown and misplaced keys
// and parses typed values (numbers in a Range, integers, strings, lists, distributions) with
// their full key paths. The scenario sections and the stage catalogue are written over it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/source_loc.h"
#include "common/value_range.h"

namespace graspsim::common::yaml {

std::string join(const std::vector<std::string>& parts, std::string_view sep);
std::string join(const std::vector<std::string_view>& parts, std::string_view sep);
std::string fmtNumber(double v);
std::string keyName(std::string_view path);  // 'path', quoted

enum class Need { kOptional, kRequired };
inline constexpr Need kRequired = Need::kRequired;

// What a node is, for "got ..." in messages.
std::string describe(const YAML::Node& n);

// The first and only YAML document of `text`. Throws YAML::ParserException at a second
// document, or at a token after the first that cannot start one; never loops (YAML::LoadAll does
// on such text in yaml-cpp 0.7).
YAML::Node loadOneDocument(const std::string& text);
// A plain (unquoted) finite number; quoted scalars are strings in the schema.
std::optional<double> scalarNumber(const YAML::Node& n);
std::optional<int64_t> scalarInteger(const YAML::Node& n);

struct Diagnostic {
  int line = 0;
  int column = 0;
  std::string text;
};

// Collects every diagnostic of one file and parses typed values out of nodes.
class Parser {
 public:
  // `source`: the file's text, which lets errors point at what YAML itself hides (the opening
  // quote of a string that never closes); it must outlive the parser.
  explicit Parser(std::string file, std::string_view source = {}) : file_(std::move(file)), source_(source) {}

  const std::string& file() const { return file_; }
  size_t errorCount() const { return errors_.size(); }

  SourceLoc loc(const YAML::Mark& m) const {
    // yaml-cpp marks are 0-based, and null (-1) for nodes without a position.
    return {file_, std::max(1, m.line + 1), std::max(1, m.column + 1)};
  }

  void error(const YAML::Mark& m, const std::string& message) { error(loc(m), message); }
  void error(const SourceLoc& l, const std::string& message) {
    errors_.push_back({l.line, l.column, l.str() + ": error: " + message});
  }

  void warning(const YAML::Mark& m, const std::string& message) {
    warnings_.push_back(loc(m).str() + ": warning: " + message);
  }
  const std::vector<std::string>& warnings() const { return warnings_; }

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
    if (const int end = quotedStringEnd(n); end > n.Mark().line + 1) {
      error(n.Mark(), keyName(path) + ": this quoted string runs on to line " + std::to_string(end + 1) +
                          "; is its closing quote missing?");
      return std::nullopt;
    }
    return n.Scalar();
  }

  // A name that goes into the generated MJCF and into file paths (DIR/<name>/<seed>): a letter
  // or '_', then letters, digits, '_', '-' or '.', at most 64 characters. Anything else (a quote,
  // '<', a space, '/') is refused here, so that no name can break the XML or leave its folder.
  std::optional<std::string> name(const YAML::Node& n, const std::string& path) {
    std::optional<std::string> v = text(n, path);
    if (!v) return v;
    const auto ok = [](unsigned char c, bool first) {
      return std::isalpha(c) || c == '_' || (!first && (std::isdigit(c) || c == '-' || c == '.'));
    };
    bool valid = v->size() <= 64;
    for (std::size_t i = 0; valid && i < v->size(); ++i) valid = ok(static_cast<unsigned char>((*v)[i]), i == 0);
    if (!valid) {
      error(n.Mark(), keyName(path) + " must be a name: a letter or '_', then letters, digits, '_', '-' or '.', "
                                      "at most 64 characters; got " + describe(n));
      return std::nullopt;
    }
    return v;
  }

  // The 0-based line on which the quoted scalar `n` closes its quote, or -1 when it is not
  // quoted or the source is unknown. A YAML quoted string may span lines, so an unclosed quote
  // silently swallows the rest of the file.
  int quotedStringEnd(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    if (source_.empty() || m.pos < 0 || static_cast<std::size_t>(m.pos) >= source_.size()) return -1;
    const char quote = source_[static_cast<std::size_t>(m.pos)];
    if (quote != '"' && quote != '\'') return -1;
    int line = m.line;
    for (std::size_t i = static_cast<std::size_t>(m.pos) + 1; i < source_.size(); ++i) {
      const char c = source_[i];
      if (c == '\n') ++line;
      if (quote == '"' && c == '\\') {
        ++i;  // an escaped character
      } else if (c == quote) {
        if (quote == '\'' && i + 1 < source_.size() && source_[i + 1] == '\'') {
          ++i;  // '' is a quote inside a single-quoted string
        } else {
          return line;
        }
      }
    }
    return line;
  }

  std::optional<bool> boolean(const YAML::Node& n, const std::string& path) {
    bool v = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
      error(n.Mark(), keyName(path) + " must be true or false, got " + describe(n));
      return std::nullopt;
    }
    return v;
  }

  std::optional<Distribution> distribution(const YAML::Node& n, const std::string& path, const Range& r);

  // A sequence of exactly N elements, each parsed by parse_one(node, "path[i]").
  template <size_t N, class ParseOne>
  auto elements(const YAML::Node& n, const std::string& path, std::string_view what, ParseOne parse_one)
      -> std::optional<std::array<typename decltype(parse_one(n, path))::value_type, N>> {
    if (!n.IsSequence() || n.size() != N) {
      const std::string got = n.IsSequence() ? std::to_string(n.size()) + " elements" : describe(n);
      error(n.Mark(),
            keyName(path) + " must be a list of " + std::to_string(N) + " " + std::string(what) + ", got " + got);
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

  // A sequence of min..max elements, each parsed by parse_one(node, "path[i]").
  template <class ParseOne>
  auto sequence(const YAML::Node& n, const std::string& path, std::string_view what, size_t min, size_t max,
                ParseOne parse_one) -> std::optional<std::vector<typename decltype(parse_one(n, path))::value_type>> {
    if (!n.IsSequence() || n.size() < min || n.size() > max) {
      const std::string got = n.IsSequence() ? std::to_string(n.size()) + " elements" : describe(n);
      const std::string count = min == max       ? std::to_string(min)
                                : max == min + 1 ? std::to_string(min) + " or " + std::to_string(max)
                                                 : std::to_string(min) + " to " + std::to_string(max);
      error(n.Mark(), keyName(path) + " must be a list of " + count + " " + std::string(what) + ", got " + got);
      return std::nullopt;
    }
    std::vector<typename decltype(parse_one(n, path))::value_type> out;
    bool ok = true;
    for (const YAML::Node& element : n) {
      auto v = parse_one(element, path + "[" + std::to_string(out.size()) + "]");
      ok = ok && v.has_value();
      out.push_back(v ? *v : typename decltype(parse_one(n, path))::value_type{});
    }
    if (!ok) return std::nullopt;
    return out;
  }

 private:
  std::optional<double> checkRange(double v, const YAML::Node& n, const std::string& path, const Range& r) {
    if (r.contains(v)) return v;
    error(n.Mark(), keyName(path) + " must be " + r.str() + ", got " + fmtNumber(v));
    return std::nullopt;
  }

  std::string file_;
  std::string_view source_;
  std::vector<Diagnostic> errors_;
  std::vector<std::string> warnings_;
};

// Keys that belong to the schema but not to this map, each with the reason.
using Misplaced = std::vector<std::pair<std::string_view, std::string>>;

// One YAML map of the schema at a key path ("objects[0]"): indexes its keys, reports a
// non-map, duplicate and unknown keys, and parses its values with their full key paths.
class Fields {
 public:
  Fields(Parser& p, const YAML::Node& node, std::string path) : p_(p), node_(node), path_(std::move(path)) {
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
      const auto why =
          std::find_if(misplaced.begin(), misplaced.end(), [&](const auto& m) { return m.first == e.key; });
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

  std::optional<double> number(std::string_view key, const Range& r = kAnyValue, Need need = Need::kOptional) {
    return parse(key, need, [&](const YAML::Node& n, const std::string& path) { return p_.number(n, path, r); });
  }
  std::optional<int64_t> integer(std::string_view key, const Range& r = kAnyValue, Need need = Need::kOptional) {
    return parse(key, need, [&](const YAML::Node& n, const std::string& path) { return p_.integer(n, path, r); });
  }
  std::optional<std::string> name(std::string_view key, Need need = Need::kOptional) {
    return parse(key, need, [&](const YAML::Node& n, const std::string& path) { return p_.name(n, path); });
  }
  std::optional<std::string> text(std::string_view key, Need need = Need::kOptional) {
    return parse(key, need, [&](const YAML::Node& n, const std::string& path) { return p_.text(n, path); });
  }
  std::optional<bool> boolean(std::string_view key) {
    return parse(key, Need::kOptional,
                 [&](const YAML::Node& n, const std::string& path) { return p_.boolean(n, path); });
  }
  std::optional<Distribution> distribution(std::string_view key, const Range& r = kAnyValue,
                                           Need need = Need::kOptional) {
    return parse(key, need, [&](const YAML::Node& n, const std::string& path) { return p_.distribution(n, path, r); });
  }
  template <size_t N>
  std::optional<std::array<double, N>> numbers(std::string_view key, const Range& r = kAnyValue,
                                               Need need = Need::kOptional) {
    return parse(key, need, [&](const YAML::Node& n, const std::string& path) {
      return p_.elements<N>(n, path, "numbers",
                            [&](const YAML::Node& e, const std::string& ep) { return p_.number(e, ep, r); });
    });
  }
  std::optional<std::vector<double>> numberList(std::string_view key, size_t min, size_t max,
                                               const Range& r = kAnyValue, Need need = Need::kOptional) {
    return parse(key, need, [&](const YAML::Node& n, const std::string& path) {
      return p_.sequence(n, path, "numbers", min, max,
                         [&](const YAML::Node& e, const std::string& ep) { return p_.number(e, ep, r); });
    });
  }
  template <size_t N>
  std::optional<std::array<int64_t, N>> integers(std::string_view key, const Range& r, Need need = Need::kOptional) {
    return parse(key, need, [&](const YAML::Node& n, const std::string& path) {
      return p_.elements<N>(n, path, "integers",
                            [&](const YAML::Node& e, const std::string& ep) { return p_.integer(e, ep, r); });
    });
  }
  template <size_t N>
  std::optional<std::array<Distribution, N>> distributions(std::string_view key, const Range& r = kAnyValue,
                                                           Need need = Need::kOptional) {
    return parse(key, need, [&](const YAML::Node& n, const std::string& path) {
      return p_.elements<N>(n, path, "numbers or distributions",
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
  auto parse(std::string_view key, Need need, ParseOne parse_one) -> decltype(parse_one(YAML::Node(), std::string())) {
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
std::optional<Distribution> checkSupport(Parser& p, const Distribution& d, const YAML::Node& n, const std::string& path,
                                         const Range& r);

}  // namespace graspsim::common::yaml
