// A JSON result file as graspsim writes them (result.json, perception.json, plan.json):
// indented, with a final newline.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace graspsim::api {

inline std::string jsonText(const nlohmann::json& j) { return j.dump(2) + "\n"; }

// Throws std::runtime_error naming the file when it cannot be written (a full disk).
inline void writeJson(const nlohmann::json& j, const std::filesystem::path& file) {
  std::ofstream out(file);
  out << jsonText(j);
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace graspsim::api
