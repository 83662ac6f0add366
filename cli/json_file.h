// A JSON result file as the subcommands write them (result.json, perception.json): indented,
// with a final newline.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace graspsim::cli {

// Throws std::runtime_error naming the file when it cannot be written (a full disk).
inline void writeJson(const nlohmann::json& j, const std::filesystem::path& file) {
  std::ofstream out(file);
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace graspsim::cli
