#include "planner/planning_scene.h"

namespace graspsim::planner {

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
  inst.objects = std::move(objects);
  return sim::Scene::compile(inst);
}

}  // namespace graspsim::planner
