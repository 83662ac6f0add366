#include "planner/planning_scene.h"

namespace graspsim::planner {

namespace {
constexpr double kSolidTableDepth = 0.75;  // m: the floor is 0.75 m below the top
}  // namespace

std::shared_ptr<const sim::Scene> compilePlanningScene(const sim::Scenario& scenario,
                                                       std::vector<sim::ObjectInstance> objects,
                                                       double padding) {
  sim::SceneInstance inst;
  inst.scenario = &scenario;
  for (sim::ObjectInstance& o : objects) {
    o.radius += padding;
    o.size += Eigen::Vector3d::Constant(2 * padding);
    o.height += 2 * padding;
    o.mass = std::max(o.mass, 0.1);  // MuJoCo needs a mass; the planner never steps the model
  }
  // The table is a 5 cm slab in the simulation; for the planner the space below it is solid
  // down to the floor, or paths (and IK solutions) would pass the arm underneath it. One deep
  // box rather than the slab plus a block below it: a random-configuration check took 16.9 us
  // instead of 23.0 us (bench/planning_bench).
  inst.table_thickness = kSolidTableDepth;
  inst.objects = std::move(objects);
  return sim::Scene::compile(inst);
}

}  // namespace graspsim::planner
