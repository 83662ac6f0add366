// The YAML diagnostics layer on its own: every error of a document at its line and column with
// its full key path, in file order, and typed values read back.
#include "common/yaml_diagnostics.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace graspsim::common::yaml {
namespace {

constexpr Range kPositiveValue{0.0, kInf, true, false};

std::string allOf(const std::vector<std::string>& errors) {
  std::string out;
  for (const std::string& e : errors) out += e + "\n";
  return out;
}

TEST(YamlDiagnosticsTest, EveryErrorIsAtItsLineWithItsKeyPathInFileOrder) {
  const std::string text =
      "part:\n"
      "  radius: -1\n"
      "  radus: 2\n"
      "  size: {uniform: [0.1, 0.2]}\n"
      "  size: 3\n";
  Parser p("f.yaml", text);
  const YAML::Node root = loadOneDocument(text);
  Fields top(p, root, "");
  Fields part(p, *top.get("part", kRequired), "part");
  part.allowOnly({"radius", "size", "height"});
  EXPECT_FALSE(part.number("radius", kPositiveValue));
  EXPECT_FALSE(part.number("height", kAnyValue, kRequired));
  const std::vector<std::string> errors = p.sortedErrors();
  ASSERT_EQ(errors.size(), 4u) << allOf(errors);
  // Sorted by position: the map's own line first (the missing key is reported at the map).
  EXPECT_EQ(errors[0], "f.yaml:2:3: error: missing required key 'part.height'") << allOf(errors);
  EXPECT_NE(errors[1].find("f.yaml:2:11: error: 'part.radius'"), std::string::npos) << allOf(errors);
  EXPECT_EQ(errors[2], "f.yaml:3:3: error: unknown key 'part.radus'; expected one of: radius, size, height");
  EXPECT_NE(errors[3].find("f.yaml:5:3: error: duplicate key 'part.size'"), std::string::npos) << allOf(errors);
}

TEST(YamlDiagnosticsTest, DistributionsAndNumbersReadBackWithTheirSupport) {
  const std::string text =
      "a: {uniform: [0.1, 0.3]}\n"
      "b: {normal: [1.0, 0.1]}\n"
      "c: 0.5\n"
      "d: {uniform: [0.3, 0.1]}\n"
      "e: '0.5'\n";
  Parser p("g.yaml", text);
  Fields f(p, loadOneDocument(text), "");
  const std::optional<Distribution> a = f.distribution("a", kPositiveValue);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->kind, Distribution::Kind::kUniform);
  EXPECT_DOUBLE_EQ(a->lo(), 0.1);
  EXPECT_DOUBLE_EQ(a->hi(), 0.3);
  EXPECT_EQ(a->loc.line, 1);
  const std::optional<Distribution> b = f.distribution("b");
  ASSERT_TRUE(b);
  EXPECT_DOUBLE_EQ(b->lo(), 1.0 - 3 * 0.1);  // a normal's support is mean +- 3 sigma
  EXPECT_EQ(f.distribution("c")->kind, Distribution::Kind::kFixed);
  EXPECT_EQ(p.errorCount(), 0u);
  EXPECT_FALSE(f.distribution("d"));  // lo > hi
  EXPECT_FALSE(f.number("e"));        // a quoted number is a string in the schema
  const std::vector<std::string> errors = p.sortedErrors();
  ASSERT_EQ(errors.size(), 2u) << allOf(errors);
  EXPECT_EQ(errors[0].rfind("g.yaml:4:", 0), 0u) << errors[0];
  EXPECT_NE(errors[1].find("g.yaml:5:4: error: 'e' must be a plain number"), std::string::npos) << errors[1];
}

TEST(YamlDiagnosticsTest, OneDocumentOnlyAndAStringThatRunsOnIsNamed) {
  EXPECT_THROW(loadOneDocument("a: 1\n---\nb: 2\n"), YAML::ParserException);
  const std::string text = "name: 'open\nseed: 3\n";
  Parser p("h.yaml", text);
  Fields f(p, loadOneDocument(text), "");
  EXPECT_FALSE(f.text("name"));
  ASSERT_EQ(p.errorCount(), 1u);
  EXPECT_NE(p.sortedErrors()[0].find("is its closing quote missing?"), std::string::npos) << p.sortedErrors()[0];
}

}  // namespace
}  // namespace graspsim::common::yaml
