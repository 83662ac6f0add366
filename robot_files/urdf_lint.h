// The lint of a URDF: the known traps of robot description files, at their lines. urdfdom gives
// no line numbers, so URDF is read here with tinyxml2 (which keeps them). The URDF converter
// (urdf_to_mjcf) refuses a file with errors; `graspsim lint` is robot_lint.h, which adds MJCF.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace graspsim::robot_files {

struct LintFinding {
  enum class Severity { kWarning, kError };
  Severity severity = Severity::kError;
  std::string file;
  int line = 0;
  std::string message;
  std::string str() const;  // "file:line: error: message"
};

struct LintReport {
  bool readable = true;  // false: not a regular file, not XML, neither <robot> nor <mujoco>
  std::string kind;      // "URDF" or "MJCF"
  std::vector<LintFinding> findings;
  int errors() const;
};

struct LintOptions {
  // package:// URIs: a package's folder by its name. Without an entry, a folder of that name
  // among the file's ancestors (ROS's layout).
  std::map<std::string, std::string> packages;
  // Collision and visual geometry may differ by this much on any bounding-box side (relative
  // to the visual's side, and at least the absolute margin) before it is a warning.
  double geometry_tolerance = 0.2;
  double geometry_margin_m = 0.005;
  // Read mesh files for that comparison (assimp); off, a mesh file is only checked to exist.
  bool compare_geometry = true;
};

// Reads `path` (a regular file of at most 64 MiB, well-formed XML) and lints it when its root is
// <robot>. An <mujoco> root gives kind "MJCF" and no findings: robot_lint.h checks those.
LintReport lintUrdf(const std::string& path, const LintOptions& options = {});

// A URDF resource (a mesh filename) as a path: package://NAME/rest through `packages` or an
// ancestor folder of the URDF named NAME, file:// and relative names against the URDF's
// folder. nullopt for a package that is nowhere.
std::optional<std::filesystem::path> urdfResourcePath(const std::string& uri, const std::string& urdf_file,
                                                      const std::map<std::string, std::string>& packages);

}  // namespace graspsim::robot_files
