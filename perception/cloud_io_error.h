// The one error type of point-cloud file readers and writers, and the bounds the readers keep to
// whatever a file declares.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace graspsim::perception {

// Cannot open, malformed or truncated file; the message names the file and, where it applies,
// the line (text) or element (binary): "mug.pcd:12: error: ...".
class CloudIoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A cloud file holds at most this many points (a 4K depth image is 8.3 million) and is at most
// this large; sizes a header declares are checked against these and against the bytes actually
// in the file before anything is allocated.
constexpr std::size_t kMaxCloudPoints = 50'000'000;
constexpr std::uintmax_t kMaxCloudFileBytes = 4ull << 30;

// The size of the regular file at `path`; throws CloudIoError for a file that does not exist, is
// not a regular file (a directory, a FIFO, a device such as /dev/zero) or is larger than
// kMaxCloudFileBytes. Checked before opening: opening a FIFO without a writer would block.
std::uintmax_t checkCloudFile(const std::string& path);

}  // namespace graspsim::perception
