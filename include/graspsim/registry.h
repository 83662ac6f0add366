// The registry of extensions: the detectors and grasp generators a scenario may name
// (`perception: {detector: NAME, grasp_generator: NAME}`), the built-in ones ("ransac",
// "builtin") and a plugin's, the stage types a plugin adds to custom stage trees
// (`task.stages: [{type: NAME, ...}]`) and its episode observers (`observers: [NAME]`). One per process, shared by the program, libgraspsim and every
// plugin; each episode makes fresh instances, so no state leaks from one episode to the next.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <graspsim/errors.h>
#include <graspsim/observer.h>
#include <graspsim/perception.h>
#include <graspsim/stage.h>

namespace graspsim {

using DetectorFactory = std::function<std::unique_ptr<Detector>()>;
using GraspGeneratorFactory = std::function<std::unique_ptr<GraspGenerator>()>;
// Makes a stage from the properties its declaration validated.
using StageFactory = std::function<std::unique_ptr<Stage>(const StageProperties&)>;
using ObserverFactory = std::function<std::unique_ptr<Observer>()>;

// Which kind of extension a name is of.
enum class ExtensionKind { kDetector, kGraspGenerator, kStage, kObserver };
// "detector", "grasp generator", "stage type", "observer"
const char* extensionKindName(ExtensionKind kind);

class Registry {
 public:
  // Registers `factory` under `name` ([a-z0-9_.-], 1 to 64 characters). Throws RegistryError
  // for a bad name or one of its kind already registered, naming who registered it first.
  void addDetector(const std::string& name, DetectorFactory factory);
  void addGraspGenerator(const std::string& name, GraspGeneratorFactory factory);
  // A stage type: also not a built-in type's name (serial, connect, ...); a declaration that
  // is not valid (a bad or repeated key, a choice without choices, min > max) is a
  // RegistryError naming the property.
  void addStage(const std::string& name, StageDeclaration declaration, StageFactory factory);
  void addObserver(const std::string& name, ObserverFactory factory);

  // A fresh instance; throws RegistryError for a name nothing registered, naming what is.
  std::unique_ptr<Detector> makeDetector(const std::string& name) const;
  std::unique_ptr<GraspGenerator> makeGraspGenerator(const std::string& name) const;
  // Also a RegistryError when the stage made is not of the declared role.
  std::unique_ptr<Stage> makeStage(const std::string& name, const StageProperties& properties) const;
  std::unique_ptr<Observer> makeObserver(const std::string& name) const;

  bool has(ExtensionKind kind, const std::string& name) const;
  std::vector<std::string> names(ExtensionKind kind) const;  // sorted
  // Who registered it: "graspsim" for the built-in ones, else the plugin's file; "" when unknown.
  std::string origin(ExtensionKind kind, const std::string& name) const;

  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;
  struct Impl;                          // internal
  Impl& impl() const { return *impl_; }  // for graspsim's own code: Impl is not installed

 private:
  Registry();
  ~Registry();
  friend Registry& registry();
  std::unique_ptr<Impl> impl_;
};

// The process's registry, with the built-in extensions.
Registry& registry();

// A name the registry cannot take or does not have.
class RegistryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace graspsim
