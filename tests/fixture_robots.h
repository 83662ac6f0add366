// The robot fixtures of tests/fixtures/robots (written by its make_robots.py): their scenarios,
// loaded through the YAML parser as a user's would be, and their scenes.
#pragma once

#include <memory>
#include <string>

#include "sim/scenario.h"
#include "sim/scene.h"

namespace graspsim::testing {

inline std::string fixturePath(const std::string& relative) {
  return std::string(GRASPSIM_SOURCE_DIR) + "/tests/fixtures/robots/" + relative;
}

// pick_cylinder with the UR5e in URDF-style frames (meshes, servos, its own names), or with the
// generic 6R or 7R arm. Static: scenes point into their scenario.
inline const sim::Scenario& yframesScenario() {
  static const sim::Scenario s = sim::loadScenario(fixturePath("pick_cylinder_ur5e_yframes.yaml"));
  return s;
}
inline const sim::Scenario& generic6rScenario() {
  static const sim::Scenario s = sim::loadScenario(fixturePath("pick_cylinder_generic6r.yaml"));
  return s;
}
inline const sim::Scenario& generic7rScenario() {  // a redundant arm: seven joints
  static const sim::Scenario s = sim::loadScenario(fixturePath("pick_cylinder_generic7r.yaml"));
  return s;
}
inline const sim::Scenario& bundledScenario() {
  static const sim::Scenario s = sim::loadScenario(std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/pick_cylinder.yaml");
  return s;
}

inline std::shared_ptr<const sim::Scene> sceneOf(const sim::Scenario& s, uint64_t seed = 1) {
  return sim::Scene::compile(sim::sample(s, seed));
}

}  // namespace graspsim::testing
