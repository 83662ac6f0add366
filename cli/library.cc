// libgraspsim's own identity; the rest of it is the public API (api/) and everything below.
#include <graspsim/version.h>

#ifndef GRASPSIM_VERSION
#error "GRASPSIM_VERSION is set by CMake"
#endif

namespace graspsim {

const char* version() { return GRASPSIM_VERSION; }

}  // namespace graspsim
