#include "planner/collision_checker.h"

#include "sim/checks.h"

#include <cmath>

namespace graspsim::planner {

CollisionChecker::CollisionChecker(std::shared_ptr<const sim::Scene> planning_scene)
    : scene_(std::move(planning_scene)),
      lower_(scene_->armLowerLimits()),
      upper_(scene_->armUpperLimits()) {}

CollisionChecker::~CollisionChecker() = default;

sim::World* CollisionChecker::acquire() const {
  std::lock_guard<std::mutex> lock(mutex_);
  ++checks_;
  if (free_.empty()) {
    all_.push_back(std::make_unique<sim::World>(scene_));  // home, gripper open: conservative
    return all_.back().get();
  }
  sim::World* w = free_.back();
  free_.pop_back();
  return w;
}

void CollisionChecker::release(sim::World* world) const {
  std::lock_guard<std::mutex> lock(mutex_);
  free_.push_back(world);
}

long CollisionChecker::checks() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return checks_;
}

bool CollisionChecker::isValid(const ArmVector& q, int allowed_object, std::string* why) const {
  for (int i = 0; i < sim::kArmDof; ++i) {
    if (q[i] < lower_[i] || q[i] > upper_[i]) {
      if (why != nullptr) *why = "joint " + std::to_string(i) + " outside its limits";
      return false;
    }
  }
  sim::World* w = acquire();
  const mjModel* m = scene_->model();
  mjData* d = w->data();
  const sim::SceneIds& ids = scene_->ids();
  for (int i = 0; i < sim::kArmDof; ++i) d->qpos[ids.arm_qpos[i]] = q[i];
  // Positions only: kinematics places the geoms, collision finds the contacts.
  mj_kinematics(m, d);
  mj_collision(m, d);
  const std::string contact = sim::unexpectedRobotContact(*scene_, d, allowed_object);
  release(w);
  if (contact.empty()) return true;
  if (why != nullptr) *why = contact;
  return false;
}

std::vector<ArmVector> sampleValidConfigurations(const CollisionChecker& checker, int n,
                                                 std::mt19937_64& rng) {
  const sim::Scene& scene = checker.scene();
  sim::World world(checker.scenePtr());
  const double table_top = scene.instance().scenario->table.height;
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), above_horizontal(-M_PI, 0.0);
  std::vector<ArmVector> out;
  while (static_cast<int>(out.size()) < n) {
    ArmVector q;
    for (int i = 0; i < sim::kArmDof; ++i) q[i] = i == 1 ? above_horizontal(rng) : angle(rng);
    if (!checker.isValid(q)) continue;
    world.setArmQ(q);
    world.forward();
    // Body origins from the upper arm on (base and shoulder sit at the base height).
    bool above = true;
    for (int b = scene.ids().first_robot_body + 2; b <= scene.ids().last_robot_body; ++b) {
      above &= world.data()->xpos[3 * b + 2] > table_top + 0.02;
    }
    if (above) out.push_back(q);
  }
  return out;
}

}  // namespace graspsim::planner
