// The JSON reading layer: a field of the wrong type or missing is an error naming the file, the
// field's path and what it must be, never the JSON library's words.
#include <gtest/gtest.h>

#include <string>

#include "common/json_reader.h"

namespace graspsim::common {
namespace {

using nlohmann::json;

// The message of the JsonInputError `body` throws, or "" when it throws none.
template <class Body>
std::string errorOf(Body&& body) {
  try {
    body();
  } catch (const JsonInputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonReaderTest, FieldsOfTheRightTypeReadBack) {
  const json j = json::parse(R"({"seed": 7, "name": "pick", "ok": true, "t": 1.5, "n": -3,
                                 "sub": {"x": 2}, "list": [{"a": 1}, {"a": 2}]})");
  const JsonReader r(j, "f.jsonl:3");
  EXPECT_EQ(r.count("seed"), 7u);
  EXPECT_EQ(r.text("name"), "pick");
  EXPECT_EQ(r.text("absent", "fallback"), "fallback");
  EXPECT_TRUE(r.flag("ok"));
  EXPECT_EQ(r.number("t", 0.0), 1.5);
  EXPECT_EQ(r.number("seed", 0.0), 7.0);  // an integer is a number
  EXPECT_EQ(r.number("absent", 4.0), 4.0);
  EXPECT_EQ(r.integer("n", 0), -3);
  EXPECT_EQ(r.object("sub").count("x"), 2u);
  EXPECT_TRUE(r.objectOrEmpty("absent").value().empty());
  const std::vector<JsonReader> list = r.objects("list");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[1].count("a"), 2u);
  EXPECT_EQ(list[1].path(), "list[1]");
  EXPECT_TRUE(r.objects("absent").empty());
}

TEST(JsonReaderTest, AWrongTypeNamesTheFileTheFieldWhatItMustBeAndWhatItIs) {
  const json j = json::parse(R"({"seed": "7", "success": "yes", "neg": -1, "scenarios": 3,
                                 "list": [{"a": 1}, 5], "sub": {"deep": {"x": null}},
                                 "long": "0123456789012345678901234567890123456789tail"})");
  const JsonReader r(j, "out/episodes.jsonl:7");
  EXPECT_EQ(errorOf([&] { r.count("seed"); }),
            "out/episodes.jsonl:7: error: 'seed' must be an unsigned integer, got the string \"7\"");
  EXPECT_EQ(errorOf([&] { r.flag("success"); }),
            "out/episodes.jsonl:7: error: 'success' must be true or false, got the string \"yes\"");
  EXPECT_EQ(errorOf([&] { r.count("neg"); }),
            "out/episodes.jsonl:7: error: 'neg' must be an unsigned integer, got the number -1");
  EXPECT_EQ(errorOf([&] { r.objects("scenarios"); }),
            "out/episodes.jsonl:7: error: 'scenarios' must be a list of objects, got the number 3");
  EXPECT_EQ(errorOf([&] { r.objects("list"); }),
            "out/episodes.jsonl:7: error: 'list[1]' must be an object, got the number 5");
  EXPECT_EQ(errorOf([&] { r.object("sub").object("deep").text("x"); }),
            "out/episodes.jsonl:7: error: 'sub.deep.x' must be a string, got null");
  EXPECT_EQ(errorOf([&] { r.text("missing"); }), "out/episodes.jsonl:7: error: 'missing' is missing (a string)");
  EXPECT_EQ(errorOf([&] { r.count("long"); }),
            "out/episodes.jsonl:7: error: 'long' must be an unsigned integer, got the string "
            "\"0123456789012345678901234567890123456789...\"");
  const json list = json::array({1, 2});
  EXPECT_EQ(errorOf([&] { JsonReader(list, "s.json").text("a"); }),
            "s.json: error: the document must be an object, got a list");
}

}  // namespace
}  // namespace graspsim::common
