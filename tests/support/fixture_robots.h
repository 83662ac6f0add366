// The bundled arms that stand for users' robots (models/, written by tools/make_robots.py), their
// scenarios (scenarios/pick_cylinder_*.yaml), loaded through the YAML parser as a user's would
// be, and their scenes; and the lint traps of tests/fixtures/lint.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "scenario/scenario.h"
#include "sim/scene.h"

namespace graspsim::testing {

inline std::string modelPath(const std::string& relative) {
  return std::string(GRASPSIM_SOURCE_DIR) + "/models/" + relative;
}
inline std::string scenarioPath(const std::string& relative) {
  return std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/" + relative;
}
// Each trap is models/ur5e_yframes/ur5e_yframes.urdf with one defect; its meshes are
// package://ur5e_yframes/, found through lintTrapPackages().
inline std::string lintTrapPath(const std::string& relative) {
  return std::string(GRASPSIM_SOURCE_DIR) + "/tests/fixtures/lint/" + relative;
}
inline std::map<std::string, std::string> lintTrapPackages() { return {{"ur5e_yframes", modelPath("ur5e_yframes")}}; }

// pick_cylinder with the UR5e in URDF-style frames (meshes, servos, its own names), or with the
// generic 6R or 7R arm. Static: scenes point into their scenario.
inline const scenario::Scenario& yframesScenario() {
  static const scenario::Scenario s = scenario::loadScenario(scenarioPath("pick_cylinder_ur5e_yframes.yaml"));
  return s;
}
inline const scenario::Scenario& generic6rScenario() {
  static const scenario::Scenario s = scenario::loadScenario(scenarioPath("pick_cylinder_generic6r.yaml"));
  return s;
}
inline const scenario::Scenario& generic7rScenario() {  // a redundant arm: seven joints
  static const scenario::Scenario s = scenario::loadScenario(scenarioPath("pick_cylinder_generic7r.yaml"));
  return s;
}
inline const scenario::Scenario& bundledScenario() {
  static const scenario::Scenario s = scenario::loadScenario(scenarioPath("pick_cylinder.yaml"));
  return s;
}

inline std::shared_ptr<const sim::Scene> sceneOf(const scenario::Scenario& s, uint64_t seed = 1) {
  return sim::Scene::compile(scenario::sample(s, seed));
}

}  // namespace graspsim::testing
