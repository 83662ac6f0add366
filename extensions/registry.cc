#include <algorithm>

#include <graspsim/registry.h>

#include "extensions/builtin.h"
#include "extensions/registry_impl.h"
#include "scenario/stage_catalogue.h"

namespace graspsim {

namespace {

bool validName(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
  });
}

std::string listed(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

template <class Factory>
void add(Registry::Impl& impl, std::map<std::string, Factory>& table, ExtensionKind kind, const std::string& name,
         Factory factory) {
  const std::string what = extensionKindName(kind);
  if (!validName(name)) {
    throw RegistryError("the " + what + " name '" + name +
                        "' is not 1 to 64 characters of lower-case letters, digits, '_', '.' and '-'");
  }
  if (!factory) throw RegistryError("the " + what + " '" + name + "' has no factory");
  if (table.count(name) != 0) {
    throw RegistryError("the " + what + " '" + name + "' is registered twice: by " + impl.origins[{kind, name}] +
                        " and by " + impl.registering);
  }
  table.emplace(name, std::move(factory));
  impl.origins[{kind, name}] = impl.registering;
  impl.added.emplace_back(kind, name);
}

template <class Factory>
std::vector<std::string> keys(const std::map<std::string, Factory>& table) {
  std::vector<std::string> out;
  for (const auto& entry : table) out.push_back(entry.first);
  return out;
}

// The factory of `name`, or a RegistryError naming what is registered.
template <class Factory>
Factory factoryOf(const Registry::Impl& impl, const std::map<std::string, Factory>& table, ExtensionKind kind,
                  const std::string& name) {
  const std::lock_guard lock(impl.mutex);
  const auto it = table.find(name);
  if (it == table.end()) {
    throw RegistryError(std::string("no ") + extensionKindName(kind) + " is registered as '" + name +
                        "' (registered: " + listed(keys(table)) + ")");
  }
  return it->second;
}

// A fresh instance, made outside the lock: a factory may use the registry (a wrapper makes the
// builtin).
template <class Product, class Factory>
std::unique_ptr<Product> make(const Registry::Impl& impl, const std::map<std::string, Factory>& table,
                              ExtensionKind kind, const std::string& name) {
  const Factory factory = factoryOf(impl, table, kind, name);
  std::unique_ptr<Product> made = factory();
  if (!made) throw RegistryError(std::string("the ") + extensionKindName(kind) + " '" + name + "' made nothing");
  return made;
}

}  // namespace

const char* extensionKindName(ExtensionKind kind) {
  switch (kind) {
    case ExtensionKind::kDetector: return "detector";
    case ExtensionKind::kGraspGenerator: return "grasp generator";
    case ExtensionKind::kStage: return "stage type";
    case ExtensionKind::kObserver: return "observer";
  }
  return "extension";
}

namespace {

const char* roleName(StageRole role) {
  switch (role) {
    case StageRole::kGenerator: return "generator";
    case StageRole::kPropagating: return "propagating";
    case StageRole::kConnecting: return "connecting";
  }
  return "unknown";
}

}  // namespace

Registry::Registry() : impl_(std::make_unique<Impl>()) {
  addDetector(extensions::kRansacDetector, [] { return extensions::makeRansacDetector(); });
  addGraspGenerator(extensions::kBuiltinGraspGenerator, [] { return extensions::makeBuiltinGraspGenerator(); });
  impl_->added.clear();
}

Registry::~Registry() = default;

void Registry::addDetector(const std::string& name, DetectorFactory factory) {
  const std::lock_guard lock(impl_->mutex);
  add(*impl_, impl_->detectors, ExtensionKind::kDetector, name, std::move(factory));
}

void Registry::addGraspGenerator(const std::string& name, GraspGeneratorFactory factory) {
  const std::lock_guard lock(impl_->mutex);
  add(*impl_, impl_->grasp_generators, ExtensionKind::kGraspGenerator, name, std::move(factory));
}

void Registry::addStage(const std::string& name, StageDeclaration declaration, StageFactory factory) {
  const std::lock_guard lock(impl_->mutex);
  add(*impl_, impl_->stages, ExtensionKind::kStage, name, std::move(factory));
  try {
    scenario::addPluginStageType(name, impl_->registering, declaration);
  } catch (const std::invalid_argument& e) {
    impl_->stages.erase(name);
    impl_->origins.erase({ExtensionKind::kStage, name});
    impl_->added.pop_back();
    throw RegistryError(e.what());
  }
}

void Registry::addObserver(const std::string& name, ObserverFactory factory) {
  const std::lock_guard lock(impl_->mutex);
  add(*impl_, impl_->observers, ExtensionKind::kObserver, name, std::move(factory));
}

std::unique_ptr<Observer> Registry::makeObserver(const std::string& name) const {
  return make<Observer>(*impl_, impl_->observers, ExtensionKind::kObserver, name);
}

std::unique_ptr<Stage> Registry::makeStage(const std::string& name, const StageProperties& properties) const {
  const StageFactory factory = factoryOf(*impl_, impl_->stages, ExtensionKind::kStage, name);
  std::unique_ptr<Stage> made = factory(properties);
  if (!made) throw RegistryError("the stage type '" + name + "' made nothing");
  const scenario::PluginStageType* declared = scenario::pluginStageType(name);
  if (declared != nullptr && made->role() != declared->role) {
    throw RegistryError("the stage type '" + name + "' is declared a " + roleName(declared->role) +
                        " stage but made a " + roleName(made->role()) + " one");
  }
  return made;
}

std::unique_ptr<Detector> Registry::makeDetector(const std::string& name) const {
  return make<Detector>(*impl_, impl_->detectors, ExtensionKind::kDetector, name);
}

std::unique_ptr<GraspGenerator> Registry::makeGraspGenerator(const std::string& name) const {
  return make<GraspGenerator>(*impl_, impl_->grasp_generators, ExtensionKind::kGraspGenerator, name);
}

bool Registry::has(ExtensionKind kind, const std::string& name) const {
  const std::lock_guard lock(impl_->mutex);
  switch (kind) {
    case ExtensionKind::kDetector: return impl_->detectors.count(name) != 0;
    case ExtensionKind::kGraspGenerator: return impl_->grasp_generators.count(name) != 0;
    case ExtensionKind::kStage: return impl_->stages.count(name) != 0;
    case ExtensionKind::kObserver: return impl_->observers.count(name) != 0;
  }
  return false;
}

std::vector<std::string> Registry::names(ExtensionKind kind) const {
  const std::lock_guard lock(impl_->mutex);
  switch (kind) {
    case ExtensionKind::kDetector: return keys(impl_->detectors);
    case ExtensionKind::kGraspGenerator: return keys(impl_->grasp_generators);
    case ExtensionKind::kStage: return keys(impl_->stages);
    case ExtensionKind::kObserver: return keys(impl_->observers);
  }
  return {};
}

std::string Registry::origin(ExtensionKind kind, const std::string& name) const {
  const std::lock_guard lock(impl_->mutex);
  const auto it = impl_->origins.find({kind, name});
  return it == impl_->origins.end() ? "" : it->second;
}

Registry& registry() {
  static Registry the_registry;
  return the_registry;
}

namespace extensions {

void startRegistering(Registry& registry, const std::string& origin) {
  const std::lock_guard lock(registry.impl().mutex);
  registry.impl().registering = origin;
  registry.impl().added.clear();
}

std::vector<std::pair<ExtensionKind, std::string>> stopRegistering(Registry& registry) {
  const std::lock_guard lock(registry.impl().mutex);
  registry.impl().registering = kBuiltInOrigin;
  return std::move(registry.impl().added);
}

void dropRegistering(Registry& registry) {
  const std::lock_guard lock(registry.impl().mutex);
  Registry::Impl& impl = registry.impl();
  for (const auto& [kind, name] : impl.added) {
    if (kind == ExtensionKind::kDetector) impl.detectors.erase(name);
    if (kind == ExtensionKind::kGraspGenerator) impl.grasp_generators.erase(name);
    if (kind == ExtensionKind::kObserver) impl.observers.erase(name);
    if (kind == ExtensionKind::kStage) {
      impl.stages.erase(name);
      scenario::removePluginStageType(name);
    }
    impl.origins.erase({kind, name});
  }
  impl.added.clear();
  impl.registering = kBuiltInOrigin;
}

}  // namespace extensions
}  // namespace graspsim
