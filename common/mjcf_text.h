// Text for generated MJCF (private to sim/): numbers that read back exactly, short numbers for
// messages, and values for double-quoted XML attributes.
#pragma once

#include <cstdio>
#include <string>

namespace graspsim::common::mjcf {

inline std::string num(double v) {  // round-trips: %.17g
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline std::string shortNum(double v) {  // for a message: as short as it reads
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Text for a double-quoted XML attribute. Names are validated identifiers already; paths are not.
inline std::string attr(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out.push_back(c);
    }
  }
  return out;
}

}  // namespace graspsim::common::mjcf
