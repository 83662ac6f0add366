// The one error type of point-cloud file readers and writers.
#pragma once

#include <stdexcept>
#include <string>

namespace graspsim::perception {

// Cannot open, malformed or truncated file; the message names the file and, where it applies,
// the line (text) or element (binary): "mug.pcd:12: error: ...".
class CloudIoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace graspsim::perception
