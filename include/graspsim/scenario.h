// A scenario (the YAML file users write, docs in README.md): loaded and validated once, then run
// for any number of seeds. Copies share one immutable scenario.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace graspsim {

class Scenario {
 public:
  const std::string& name() const;
  const std::string& file() const;    // the path it was loaded from
  const std::string& target() const;  // the object the task picks
  std::string taskType() const;       // "pick", "pick_place" or "custom"
  uint64_t seed() const;              // the scenario's default seed
  // What loading it noticed that is not an error (each "file:line:column: warning: ...").
  const std::vector<std::string>& warnings() const;

  struct Data;  // internal
  const Data& data() const { return *data_; }

 private:
  explicit Scenario(std::shared_ptr<const Data> data) : data_(std::move(data)) {}
  friend Scenario loadScenario(const std::string& path);
  std::shared_ptr<const Data> data_;
};

// Reads and validates a scenario file. Throws InputError with every error.
Scenario loadScenario(const std::string& path);

// Where the bundled models/, scenarios/ and suites/ are: PREFIX/share/graspsim for an installed
// graspsim, found from where libgraspsim is, never from the source tree.
std::string dataDir();

// dataDir()/scenarios/NAME.yaml ("pick_cylinder"). Throws InputError naming the scenarios there
// when there is no such file.
std::string bundledScenario(const std::string& name);

}  // namespace graspsim
