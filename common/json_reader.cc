#include "common/json_reader.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace graspsim::common {

using nlohmann::json;

namespace {

constexpr std::size_t kShownText = 40;  // characters of a wrong string value shown in a message

}  // namespace

std::string describeJson(const json& value) {
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return std::string("the boolean ") + (value.get<bool>() ? "true" : "false");
    case json::value_t::string: {
      const std::string& s = value.get_ref<const std::string&>();
      const json shown = s.size() > kShownText ? s.substr(0, kShownText) + "..." : s;
      return "the string " + shown.dump();
    }
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return "the number " + value.dump();
    case json::value_t::array:
      return "a list";
    case json::value_t::object:
      return "an object";
    default:
      return "a binary value";
  }
}

JsonReader::JsonReader(const json& value, std::string where, std::string path)
    : value_(&value), where_(std::move(where)), path_(std::move(path)) {}

std::string JsonReader::keyPath(std::string_view key) const {
  if (key.empty()) return path_;
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void JsonReader::fail(std::string_view key, const std::string& what) const {
  const std::string path = keyPath(key);
  throw JsonInputError(where_ + ": error: " + (path.empty() ? "the document" : "'" + path + "'") + " " + what);
}

void JsonReader::wrongType(std::string_view key, const char* must_be, const json& got) const {
  fail(key, std::string("must be ") + must_be + ", got " + describeJson(got));
}

void JsonReader::requireObject() const {
  if (!value_->is_object()) wrongType("", "an object", *value_);
}

const json* JsonReader::field(std::string_view key) const {
  requireObject();
  const auto it = value_->find(key);
  return it == value_->end() ? nullptr : &*it;
}

bool JsonReader::has(std::string_view key) const { return field(key) != nullptr; }

const json& JsonReader::required(std::string_view key, const char* must_be) const {
  const json* v = field(key);
  if (v == nullptr) fail(key, std::string("is missing (") + must_be + ")");
  return *v;
}

std::string JsonReader::text(std::string_view key) const {
  const json& v = required(key, "a string");
  if (!v.is_string()) wrongType(key, "a string", v);
  return v.get<std::string>();
}

std::string JsonReader::text(std::string_view key, std::string_view fallback) const {
  const json* v = field(key);
  if (v == nullptr) return std::string(fallback);
  if (!v->is_string()) wrongType(key, "a string", *v);
  return v->get<std::string>();
}

uint64_t JsonReader::count(std::string_view key) const {
  const json& v = required(key, "an unsigned integer");
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<int64_t>() >= 0))
    wrongType(key, "an unsigned integer", v);
  return v.get<uint64_t>();
}

int64_t JsonReader::integer(std::string_view key, int64_t fallback) const {
  const json* v = field(key);
  if (v == nullptr) return fallback;
  if (!v->is_number_integer()) wrongType(key, "an integer", *v);
  return v->get<int64_t>();
}

double JsonReader::number(std::string_view key, double fallback) const {
  const json* v = field(key);
  if (v == nullptr) return fallback;
  if (!v->is_number()) wrongType(key, "a number", *v);
  return v->get<double>();
}

double JsonReader::number(std::string_view key) const {
  const json& v = required(key, "a finite number");
  if (!v.is_number() || !std::isfinite(v.get<double>())) wrongType(key, "a finite number", v);
  return v.get<double>();
}

std::vector<double> JsonReader::numbers(std::string_view key, std::size_t size) const {
  const std::string must_be = "a list of " + std::to_string(size) + " finite numbers";
  const json& v = required(key, must_be.c_str());
  const auto ok = [](const json& x) { return x.is_number() && std::isfinite(x.get<double>()); };
  if (!v.is_array() || v.size() != size || !std::all_of(v.begin(), v.end(), ok)) wrongType(key, must_be.c_str(), v);
  std::vector<double> out;
  for (const json& x : v) out.push_back(x.get<double>());
  return out;
}

bool JsonReader::flag(std::string_view key) const {
  const json& v = required(key, "true or false");
  if (!v.is_boolean()) wrongType(key, "true or false", v);
  return v.get<bool>();
}

JsonReader JsonReader::object(std::string_view key) const {
  const json& v = required(key, "an object");
  if (!v.is_object()) wrongType(key, "an object", v);
  return JsonReader(v, where_, keyPath(key));
}

JsonReader JsonReader::objectOrEmpty(std::string_view key) const {
  static const json kEmpty = json::object();
  const json* v = field(key);
  if (v == nullptr) return JsonReader(kEmpty, where_, keyPath(key));
  if (!v->is_object()) wrongType(key, "an object", *v);
  return JsonReader(*v, where_, keyPath(key));
}

std::vector<JsonReader> JsonReader::objects(std::string_view key) const {
  std::vector<JsonReader> out;
  const json* v = field(key);
  if (v == nullptr) return out;
  if (!v->is_array()) wrongType(key, "a list of objects", *v);
  for (std::size_t i = 0; i < v->size(); ++i) {
    JsonReader element((*v)[i], where_, keyPath(key) + "[" + std::to_string(i) + "]");
    element.requireObject();
    out.push_back(std::move(element));
  }
  return out;
}

}  // namespace graspsim::common
