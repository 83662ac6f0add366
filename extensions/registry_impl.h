// The registry's insides, for the plugin loader: who is registering now, so that every name
// records its origin (the plugin's file), and what a plugin registered.
#pragma once

#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <graspsim/registry.h>

namespace graspsim {

namespace extensions {
// The origin of what graspsim registers itself (Registry::origin).
inline constexpr const char* kBuiltInOrigin = "graspsim";
}  // namespace extensions

struct Registry::Impl {
  mutable std::mutex mutex;
  std::map<std::string, DetectorFactory> detectors;
  std::map<std::string, GraspGeneratorFactory> grasp_generators;
  std::map<std::string, StageFactory> stages;  // their declarations: scenario::pluginStageType
  std::map<std::string, ObserverFactory> observers;
  std::map<std::pair<ExtensionKind, std::string>, std::string> origins;
  std::string registering = extensions::kBuiltInOrigin;  // the origin of what is added now
  // What was added since the last startRegistering: a plugin's names.
  std::vector<std::pair<ExtensionKind, std::string>> added;
};

namespace extensions {

// Marks what is added from now on as `origin`'s; clears the list of added names.
void startRegistering(Registry& registry, const std::string& origin);
// What was added since startRegistering; the origin goes back to "graspsim".
std::vector<std::pair<ExtensionKind, std::string>> stopRegistering(Registry& registry);
// Removes what was added since startRegistering (a plugin whose registration failed).
void dropRegistering(Registry& registry);

}  // namespace extensions
}  // namespace graspsim
