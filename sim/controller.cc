#include "sim/controller.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace graspsim::sim {

using scenario::RobotSpec;
using scenario::Scenario;

PdGains PdGains::forArm(int dof) {
  if (dof != 6 && dof != 7) {
    throw std::invalid_argument("PdGains::forArm: no built-in gains for an arm of " + std::to_string(dof) + " joints");
  }
  PdGains g;
  g.kp.resize(dof);
  g.kd.resize(dof);
  // Stiff on the big joints, softer on the wrist; damping near critical for the joints'
  // effective inertia (link inertia + 0.1 kg*m^2 armature) and stable at a 1 ms step.
  if (dof == 7) {
    g.kp << 4000, 4000, 3000, 3000, 800, 800, 500;
    g.kd << 160, 160, 110, 110, 20, 20, 12;
  } else {
    g.kp << 4000, 4000, 3000, 800, 800, 500;
    g.kd << 160, 160, 110, 20, 20, 12;
  }
  return g;
}

PdGains PdGains::forScene(const Scene& scene) {
  const Scenario* scenario = scene.instance().scenario;
  if (scenario == nullptr || scenario->robot.kp.empty()) return forArm(scene.armDof());
  const RobotSpec& robot = scenario->robot;
  // The sizes are the scenario's; the constructor checks them against the arm.
  return {Eigen::Map<const ArmVector>(robot.kp.data(), static_cast<Eigen::Index>(robot.kp.size())),
          Eigen::Map<const ArmVector>(robot.kd.data(), static_cast<Eigen::Index>(robot.kd.size()))};
}

Controller::Controller(const Scene& scene) : Controller(scene, PdGains::forScene(scene)) {}

Controller::Controller(const Scene& scene, PdGains gains)
    : scene_(scene),
      gains_(std::move(gains)),
      torque_limit_(scene.armTorqueLimits()),
      last_tau_(ArmVector::Zero(scene.armDof())) {
  if (gains_.kp.size() != scene.armDof() || gains_.kd.size() != scene.armDof()) {
    throw std::invalid_argument("Controller: " + std::to_string(gains_.kp.size()) + " stiffnesses and " +
                                std::to_string(gains_.kd.size()) + " dampings for an arm of " +
                                std::to_string(scene.armDof()) + " joints");
  }
}

void Controller::setTrajectory(JointTrajectory traj, double start_time) {
  if (!traj.empty() && traj.points().front().q.size() != scene_.armDof()) {
    throw std::invalid_argument("Controller: a trajectory of " + std::to_string(traj.points().front().q.size()) +
                                " joints for an arm of " + std::to_string(scene_.armDof()));
  }
  traj_ = std::move(traj);
  start_time_ = start_time;
}

void Controller::hold(const ArmVector& q) {
  setTrajectory(JointTrajectory({{0.0, q, ArmVector::Zero(q.size())}}), 0.0);
}

void Controller::setGripper(GripperMode mode, double force) {
  gripper_mode_ = mode;
  gripper_force_ = force;
}

ArmVector Controller::desiredQ(double time) const { return traj_.sample(time - start_time_).q; }

void Controller::update(const mjData* d, mjtNum* ctrl) const {
  const SceneIds& ids = scene_.ids();
  if (!traj_.empty()) {
    const JointSample ref = traj_.sample(d->time - start_time_);
    for (int i = 0; i < last_tau_.size(); ++i) {
      const double q = d->qpos[ids.arm_qpos[i]], qd = d->qvel[ids.arm_dof[i]];
      last_tau_[i] = gains_.kp[i] * (ref.q[i] - q) + gains_.kd[i] * (ref.qd[i] - qd) +
                     d->qfrc_bias[ids.arm_dof[i]];
      ctrl[ids.arm_actuator[i]] = std::clamp(last_tau_[i], -torque_limit_[i], torque_limit_[i]);
    }
  } else {
    // No reference yet: gravity compensation only.
    for (int i = 0; i < last_tau_.size(); ++i) {
      last_tau_[i] = d->qfrc_bias[ids.arm_dof[i]];
      ctrl[ids.arm_actuator[i]] = std::clamp(last_tau_[i], -torque_limit_[i], torque_limit_[i]);
    }
  }
  // Positive tendon force opens (widens), negative closes.
  ctrl[ids.gripper_actuator] = gripper_mode_ == GripperMode::kClose ? -gripper_force_ : gripper_force_;
}

void controlStep(World& world, const Controller& controller, bool inject_nan) {
  const mjModel* m = world.model();
  mjData* d = world.data();
  mj_step1(m, d);
  controller.update(d, d->ctrl);
  if (inject_nan) d->qfrc_applied[0] = std::numeric_limits<mjtNum>::quiet_NaN();
  mj_step2(m, d);
  if (inject_nan) d->qfrc_applied[0] = 0;
}

}  // namespace graspsim::sim
