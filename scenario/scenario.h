// Scenario: the validated, immutable description of a grasping experiment, parsed from YAML
// (its one concrete draw for a seed is scenario/sample.h's SceneInstance).
//
//   Scenario s = loadScenario("scenarios/pick_cylinder.yaml");   // throws ScenarioError
//
// Lengths are metres, angles in the YAML are degrees (keys end in _deg), masses kg, forces N,
// times seconds. The world frame has z up; the table top is the plane z = table.height.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenario/cameras.h"
#include "scenario/objects.h"
#include "scenario/robot.h"
#include "scenario/task.h"

namespace graspsim::scenario {

// An episode observer the scenario names (`observers: [NAME, ...]`): a plugin's, loaded with
// --plugin (include/graspsim/observer.h); its metrics land under plugins.NAME in result.json.
struct ObserverSpec {
  std::string name;
  SourceLoc loc;
};

struct Scenario {
  std::string file;            // the path it was loaded from
  std::string name;
  uint64_t seed = 0;           // default seed when the CLI gives none
  RobotSpec robot;
  GripperSpec gripper;
  TableSpec table;
  std::vector<ObjectSpec> objects;
  std::vector<CameraSpec> cameras;
  PerceptionSpec perception;
  TaskSpec task;
  SuccessSpec success;
  BudgetSpec budgets;
  std::vector<ObserverSpec> observers;
  // "file:line:column: warning: ..." for what loads but may not be what the author meant (a
  // mesh that collides as a hull much larger than itself); the CLI prints them.
  std::vector<std::string> warnings;
};

// All validation errors of one file, each "file:line:column: error: message".
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<std::string> errors);
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::vector<std::string> errors_;
};

// Parses and validates; collects every error of the file and throws them together.
Scenario loadScenario(const std::string& path);
Scenario parseScenario(const std::string& yaml_text, const std::string& file_name);

}  // namespace graspsim::scenario
