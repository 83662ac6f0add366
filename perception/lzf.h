// LZF decompression (the codec of PCD's DATA binary_compressed).
#pragma once

#include <cstddef>
#include <cstdint>

namespace graspsim::perception {

// Decompresses `in_size` bytes into `out`, which holds `out_size` bytes. Returns the number of
// bytes written, or -1 when the stream is corrupt or does not fit in `out`.
long lzfDecompress(const uint8_t* in, size_t in_size, uint8_t* out, size_t out_size);

}  // namespace graspsim::perception
