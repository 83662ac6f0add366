// Reading JSON that graspsim may not have written itself, or that was damaged since (episode
// records, summaries, baselines): each field by name with the type it must have. A field that is
// missing or of another type is a JsonInputError naming where (the file, and its line), the
// field's path in the document, what it must be and what it is: never the JSON library's words.
//
//   const JsonReader record(json, "out/episodes.jsonl:7");
//   const uint64_t seed = record.count("seed");  // "out/episodes.jsonl:7: error: 'seed' must be
//                                                //  an unsigned integer, got the string "7""
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace graspsim::common {

class JsonInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What a JSON value is, for a message: `the string "7"`, `the number 3`, `a list`, `null`.
std::string describeJson(const nlohmann::json& value);

class JsonReader {
 public:
  // `value` must outlive the reader. `where`: "FILE" or "FILE:LINE"; `path`: the value's place in
  // its document ("" for the whole document, "scenarios[2]").
  JsonReader(const nlohmann::json& value, std::string where, std::string path = "");

  const nlohmann::json& value() const { return *value_; }
  const std::string& path() const { return path_; }

  // The value must be an object; throws naming what it is instead.
  void requireObject() const;
  bool has(std::string_view key) const;

  std::string text(std::string_view key) const;
  std::string text(std::string_view key, std::string_view fallback) const;  // absent: fallback
  uint64_t count(std::string_view key) const;                               // an unsigned integer
  int64_t integer(std::string_view key, int64_t fallback) const;            // absent: fallback
  double number(std::string_view key, double fallback) const;               // absent: fallback
  double number(std::string_view key) const;                                // a finite number
  std::vector<double> numbers(std::string_view key, std::size_t size) const;  // `size` finite numbers
  bool flag(std::string_view key) const;
  JsonReader object(std::string_view key) const;
  JsonReader objectOrEmpty(std::string_view key) const;  // absent: an empty object
  // A list of objects; absent: empty.
  std::vector<JsonReader> objects(std::string_view key) const;

  // Throws JsonInputError: "WHERE: error: 'PATH.KEY' WHAT".
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;

 private:
  const nlohmann::json* field(std::string_view key) const;  // nullptr: absent
  const nlohmann::json& required(std::string_view key, const char* must_be) const;
  [[noreturn]] void wrongType(std::string_view key, const char* must_be, const nlohmann::json& got) const;
  std::string keyPath(std::string_view key) const;

  const nlohmann::json* value_;
  std::string where_, path_;
};

}  // namespace graspsim::common
