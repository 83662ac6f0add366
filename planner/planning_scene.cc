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
  // The table is a 5 cm slab in the simulation; for the planner the space below it is solid too,
  // or paths (and IK solutions) would pass the arm underneath it.
  const sim::TableSpec& table = scenario.table;
  constexpr double kBelowDepth = 0.7;
  sim::ObjectInstance below;
  below.name = "below_table";
  below.shape = sim::ShapeKind::kBox;
  below.size = Eigen::Vector3d(table.size[0], table.size[1], kBelowDepth);
  below.height = kBelowDepth;
  below.mass = 1.0;
  below.X_WO.translation() << table.center_xy[0], table.center_xy[1], table.height - 0.05 - kBelowDepth / 2;
  objects.push_back(below);
  inst.objects = std::move(objects);
  return sim::Scene::compile(inst);
}

}  // namespace graspsim::planner
