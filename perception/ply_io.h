// PLY point-cloud files (vertices only).
#pragma once

#include <string>

#include "perception/cloud.h"
#include "perception/cloud_io_error.h"

namespace graspsim::perception {

// Binary little-endian, finite points only (`keep_invalid`: every point, NaN ones too, so that
// vertex i is cloud point i), float x y z and uchar red green blue when the cloud has colours.
// Throws CloudIoError when the file cannot be written.
void writePly(const std::string& path, const PointCloud& cloud, bool keep_invalid = false);

// ascii and binary_little_endian; the vertex element's x y z [red green blue] properties of any
// scalar type are read, other properties and elements after the vertices are ignored. Returns an
// unorganized cloud (height 1). Throws CloudIoError naming the file and the line or vertex.
PointCloud readPly(const std::string& path);

// The same, of a file's bytes already in memory (`path` names it in errors); the fuzz target's
// entry point.
PointCloud parsePly(const std::string& bytes, const std::string& path);

}  // namespace graspsim::perception
