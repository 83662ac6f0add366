// Scenarios built in code for sim tests, independent of the YAML parser.
#pragma once

#include <string>

#include "scenario/sample.h"
#include "scenario/scenario.h"

namespace graspsim::sim::testing {

inline std::string modelPath() { return std::string(GRASPSIM_SOURCE_DIR) + "/models/ur5e_gripper.xml"; }

// Robot at the origin on a table whose top is z = 0, one camera looking at the workspace.
inline scenario::Scenario basicScenario() {
  scenario::Scenario s;
  s.file = "<test>";
  s.name = "test";
  s.robot.model = modelPath();
  s.robot.home = {0, -1.5708, 1.5708, -1.5708, -1.5708, 0};
  s.robot.base_yaw_deg = 180;  // the UR base frame faces -x
  s.table.size = {1.1, 1.2};
  s.table.center_xy = {0.35, 0.0};
  s.table.height = 0.0;
  scenario::CameraSpec cam;
  cam.name = "front";
  cam.position = {common::Distribution::fixed(1.1), common::Distribution::fixed(0.0),
                  common::Distribution::fixed(0.65)};
  cam.look_at = std::array<common::Distribution, 3>{common::Distribution::fixed(0.45), common::Distribution::fixed(0.0),
                                            common::Distribution::fixed(0.0)};
  cam.near = 0.1;
  cam.far = 3.0;
  s.cameras.push_back(cam);
  return s;
}

inline scenario::ObjectInstance cylinder(const std::string& name, double x, double y, double r, double h,
                               double mass = 0.3, double friction = 1.0) {
  scenario::ObjectInstance o;
  o.name = name;
  o.shape = scenario::ShapeKind::kCylinder;
  o.radius = r;
  o.height = h;
  o.mass = mass;
  o.friction = friction;
  o.X_WO.translation() << x, y, h / 2;
  o.rgba = {0.8f, 0.2f, 0.2f, 1.0f};
  return o;
}

// An instance of a scenario whose objects are given here instead of drawn (its cameras are
// sampled as usual).
inline scenario::SceneInstance instanceOf(const scenario::Scenario& s, std::vector<scenario::ObjectInstance> objects) {
  scenario::SceneInstance inst = sample(s, 0);
  inst.objects = std::move(objects);
  return inst;
}

}  // namespace graspsim::sim::testing
