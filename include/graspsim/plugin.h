// Plugins: a shared library that adds its detectors and grasp generators to the registry.
//
//   #include <graspsim/plugin.h>
//   GRASPSIM_PLUGIN(registry) {
//     registry.addGraspGenerator("rerank", [] { return std::make_unique<Rerank>(); });
//   }
//
// The macro defines the two entry points graspsim looks for: graspsim_plugin_version (the
// graspsim the plugin was built against: while graspsim is 0.x, a plugin of another minor
// version is refused) and graspsim_plugin, which registers. graspsim loads plugins only from
// its command line (--plugin FILE.so) or from a program that calls loadPlugin: a scenario never
// names one, so that a scenario from someone else cannot run native code.
#pragma once

#include <string>
#include <vector>

#include <graspsim/errors.h>
#include <graspsim/registry.h>
#include <graspsim/version.h>

#define GRASPSIM_PLUGIN(registry_name)                                                      \
  extern "C" __attribute__((visibility("default"))) const char* graspsim_plugin_version() { \
    return GRASPSIM_VERSION_STRING;                                                         \
  }                                                                                         \
  extern "C" __attribute__((visibility("default"))) void graspsim_plugin(::graspsim::Registry& registry_name)

namespace graspsim {

struct PluginInfo {
  std::string file;           // absolute
  std::string sha256;         // of the file
  std::string built_against;  // the graspsim version of its headers
  std::vector<std::string> names;  // what it registered: "grasp generator 'rerank'", ...
};

// Loads a plugin into the process and lets it register. Throws InputError naming the file: no
// such file, not a shared library, no entry points, a version mismatch, a registration that
// throws or takes a name already taken (nothing of a failed plugin stays registered). The same
// file loaded again is loaded once. Load plugins before episodes run: loading is not meant to
// race with them.
const PluginInfo& loadPlugin(const std::string& path);

// Every plugin loaded, in load order.
std::vector<PluginInfo> loadedPlugins();

}  // namespace graspsim
