#include "planner/planning_scene.h"

#include <algorithm>
#include <stdexcept>

namespace graspsim::planner {

namespace {
constexpr double kSolidTableDepth = 0.75;  // m: the floor is 0.75 m below the top

std::pair<int, int> ordered(int a, int b) { return a < b ? std::pair{a, b} : std::pair{b, a}; }
}  // namespace

void AllowedCollisions::allow(int body_a, int body_b) { pairs_.insert(ordered(body_a, body_b)); }
void AllowedCollisions::forbid(int body_a, int body_b) { pairs_.erase(ordered(body_a, body_b)); }

void AllowedCollisions::allow(const std::vector<int>& group_a, const std::vector<int>& group_b) {
  for (int a : group_a) {
    for (int b : group_b) allow(a, b);
  }
}

void AllowedCollisions::forbid(const std::vector<int>& group_a, const std::vector<int>& group_b) {
  for (int a : group_a) {
    for (int b : group_b) forbid(a, b);
  }
}

bool AllowedCollisions::allowed(int body_a, int body_b) const {
  return pairs_.count(ordered(body_a, body_b)) > 0;
}

PlanningScene::PlanningScene(const scenario::Scenario& scenario, std::vector<scenario::ObjectInstance> objects,
                             double padding)
    : padding_(padding) {
  scenario::SceneInstance inst;
  inst.scenario = &scenario;
  for (scenario::ObjectInstance& o : objects) {
    o.radius += padding;
    o.size += Eigen::Vector3d::Constant(2 * padding);
    o.height += 2 * padding;
    o.mass = std::max(o.mass, 0.1);  // MuJoCo needs a mass; the planner never steps the model
    o.fixed = true;
    X_WO_.push_back(o.X_WO);
  }
  // The table is a 5 cm slab in the simulation; for the planner the space below it is solid
  // down to the floor, or paths (and IK solutions) would pass the arm underneath it. Then the
  // floor is redundant.
  inst.table_thickness = kSolidTableDepth;
  inst.table_top_padding = kTablePadding;
  inst.floor = false;
  inst.objects = std::move(objects);
  model_ = sim::Scene::compile(inst);
  worlds_ = std::make_shared<WorldPool>(model_);
  gripper_width_ = model_->maxGripperWidth();
}

sim::World* WorldPool::acquire() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (free_.empty()) {
    all_.push_back(std::make_unique<sim::World>(model_));
    return all_.back().get();
  }
  sim::World* w = free_.back();
  free_.pop_back();
  return w;
}

void WorldPool::release(sim::World* world) {
  std::lock_guard<std::mutex> lock(mutex_);
  free_.push_back(world);
}

int PlanningScene::objectIndex(const std::string& name) const {
  const auto& objects = model_->instance().objects;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

void PlanningScene::setObjectPose(int i, const Eigen::Isometry3d& X_WO) { X_WO_.at(i) = X_WO; }

void PlanningScene::attach(int object, const Eigen::Isometry3d& X_TO) {
  if (object < 0 || object >= objectCount()) {
    throw std::out_of_range("attach: no object " + std::to_string(object));
  }
  attached_ = AttachedObject{object, X_TO};
}

void PlanningScene::detach(const Eigen::Isometry3d& X_WT) {
  if (!attached_) return;
  X_WO_[attached_->object] = X_WT * attached_->X_TO;
  attached_.reset();
}

void PlanningScene::setGripperWidth(double width) {
  gripper_width_ = std::clamp(width, 0.0, model_->maxGripperWidth());
}

std::vector<int> PlanningScene::fingerBodies() const {
  return {model_->ids().finger_left_body, model_->ids().finger_right_body};
}

std::vector<int> PlanningScene::gripperBodies() const {
  const sim::SceneIds& ids = model_->ids();
  return {ids.gripper_body, ids.finger_left_body, ids.finger_right_body};
}

std::vector<int> PlanningScene::robotBodies() const {
  std::vector<int> bodies;
  for (int b = model_->ids().first_robot_body; b <= model_->ids().last_robot_body; ++b) bodies.push_back(b);
  return bodies;
}

}  // namespace graspsim::planner
