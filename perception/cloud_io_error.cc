#include "perception/cloud_io_error.h"

#include <filesystem>

namespace graspsim::perception {

std::uintmax_t checkCloudFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw CloudIoError(path + ": error: cannot open for reading: no such file");
  if (!fs::is_regular_file(status)) {
    throw CloudIoError(path + ": error: not a regular file (" +
                       (fs::is_directory(status) ? std::string("a directory")
                        : fs::is_fifo(status)    ? std::string("a FIFO")
                                                 : std::string("a device or socket")) +
                       ")");
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw CloudIoError(path + ": error: cannot read its size: " + ec.message());
  if (size > kMaxCloudFileBytes) {
    throw CloudIoError(path + ": error: " + std::to_string(size) + " bytes, more than the limit of " +
                       std::to_string(kMaxCloudFileBytes) + " for a cloud file");
  }
  return size;
}

}  // namespace graspsim::perception
