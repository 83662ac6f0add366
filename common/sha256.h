// SHA-256 (OpenSSL) of a file or of bytes, as lowercase hex: the identity of a scenario file in
// a batch's records and of a compiled model in a recording.
#pragma once

#include <string>
#include <string_view>

namespace graspsim::common {

// Throws std::runtime_error naming the file when it cannot be read.
std::string sha256OfFile(const std::string& path);
std::string sha256Of(std::string_view bytes);

}  // namespace graspsim::common
