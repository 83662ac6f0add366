#include "perception/lzf.h"

#include <cstring>

namespace graspsim::perception {

// Format (liblzf): a control byte c < 32 is followed by c + 1 literal bytes; otherwise it is a
// back-reference of length (c >> 5) + 2 (length field 7 means one more length byte follows) at
// distance ((c & 31) << 8) + next byte + 1 back from the output position. Copies go byte by byte
// because a reference may overlap the bytes it produces (run-length encoding).
long lzfDecompress(const uint8_t* in, size_t in_size, uint8_t* out, size_t out_size) {
  size_t ip = 0, op = 0;
  while (ip < in_size) {
    const size_t ctrl = in[ip++];
    if (ctrl < 32) {
      const size_t length = ctrl + 1;
      if (ip + length > in_size || op + length > out_size) return -1;
      std::memcpy(out + op, in + ip, length);
      ip += length;
      op += length;
      continue;
    }
    size_t length = ctrl >> 5;
    if (length == 7) {
      if (ip >= in_size) return -1;
      length += in[ip++];
    }
    length += 2;
    if (ip >= in_size) return -1;
    const size_t distance = ((ctrl & 31) << 8) + in[ip++] + 1;
    if (distance > op || op + length > out_size) return -1;
    for (size_t k = 0; k < length; ++k, ++op) out[op] = out[op - distance];
  }
  return long(op);
}

}  // namespace graspsim::perception
