// PCD point-cloud files (Point Cloud Library format, v0.6/v0.7).
#pragma once

#include <string>

#include "perception/cloud.h"
#include "perception/cloud_io_error.h"

namespace graspsim::perception {

// DATA ascii, binary and binary_compressed (LZF, fields stored column-wise). Fields x y z are
// required; rgb or rgba (packed 0x(AA)RRGGBB, as float bits or uint32) fill the colours; other
// fields are skipped. WIDTH x HEIGHT is kept: HEIGHT > 1 gives an organized cloud with its NaN
// points in place. Throws CloudIoError naming the file and the line (header, ascii data) or the
// point (binary) on a malformed, truncated or unsupported file.
PointCloud readPcd(const std::string& path);

// The same, of a file's bytes already in memory (`path` names it in errors); the fuzz target's
// entry point.
PointCloud parsePcd(const std::string& bytes, const std::string& path);

}  // namespace graspsim::perception
