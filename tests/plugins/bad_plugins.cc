// Plugins that must be refused, one per build (BAD_PLUGIN selects): built against another
// graspsim, no entry point, a registration that throws, a name taken twice, a crash while
// registering.
#include <graspsim/plugin.h>

#include <csignal>
#include <stdexcept>

#if BAD_PLUGIN == 1  // another minor version
extern "C" __attribute__((visibility("default"))) const char* graspsim_plugin_version() { return "0.99.0"; }
extern "C" __attribute__((visibility("default"))) void graspsim_plugin(graspsim::Registry&) {}
#elif BAD_PLUGIN == 2  // a shared library without the entry points
extern "C" __attribute__((visibility("default"))) int not_a_plugin() { return 1; }
#elif BAD_PLUGIN == 3  // registering throws, after a name it registered
GRASPSIM_PLUGIN(registry) {
  registry.addDetector("test_half_registered", [] { return graspsim::registry().makeDetector("ransac"); });
  throw std::runtime_error("no licence server");
}
#elif BAD_PLUGIN == 4  // a name graspsim has
GRASPSIM_PLUGIN(registry) {
  registry.addGraspGenerator("builtin", [] { return graspsim::registry().makeGraspGenerator("builtin"); });
}
#elif BAD_PLUGIN == 5  // crashes while registering
GRASPSIM_PLUGIN(registry) {
  (void)registry;
  std::raise(SIGSEGV);
}
#endif
