// The 1 kHz controller: joint PD + gravity/Coriolis compensation on the arm's torque actuators,
// tracking a JointTrajectory, and force control of the gripper.
//
//   tau = Kp (q_d - q) + Kd (qd_d - qd) + qfrc_bias, clamped to the actuators' torque limits.
//
// One control update per physics step: mj_step1 (positions, velocities, qfrc_bias), then
// update() writes ctrl, then mj_step2. Nothing is allocated per step.
#pragma once

#include "sim/scene.h"
#include "sim/trajectory.h"

namespace graspsim::sim {

struct PdGains {
  ArmVector kp, kd;  // N*m/rad, N*m*s/rad
  // Tuned on the bundled UR5e (a 1 ms step, 0.1 kg*m^2 armature) and used for any six-joint
  // arm; a seven-joint arm (shoulder, upper-arm roll, elbow, wrist) gets the elbow's gains on its
  // fourth joint too.
  static PdGains forArm(int dof);
  // The scenario's robot.gains when it gives them, else forArm.
  static PdGains forScene(const Scene& scene);
};

enum class GripperMode { kOpen, kClose };

class Controller {
 public:
  explicit Controller(const Scene& scene);  // PdGains::forScene(scene)
  Controller(const Scene& scene, PdGains gains);  // as many gains as the arm has joints

  // Follows traj from the given world time on; before any trajectory, holds the current pose.
  // traj and q are of the arm's joint count (std::invalid_argument otherwise).
  void setTrajectory(JointTrajectory traj, double start_time);
  void hold(const ArmVector& q);  // regulate to q at rest
  bool trajectoryDone(double time) const { return time >= start_time_ + traj_.duration(); }
  bool tracking() const { return !traj_.empty(); }  // false before the first trajectory or hold
  void setGripper(GripperMode mode, double force);  // force per finger, N

  // Writes the arm torques and the gripper force into d->ctrl. Call between mj_step1 and
  // mj_step2 (or after mj_forward), when qfrc_bias is current.
  void update(const mjData* d, mjtNum* ctrl) const;
  // Arm torque commanded before clamping in the last update, N*m (for limit checks in tests).
  const ArmVector& lastUnclampedTorque() const { return last_tau_; }
  ArmVector desiredQ(double time) const;  // while tracking()

 private:
  const Scene& scene_;
  PdGains gains_;
  ArmVector torque_limit_;
  JointTrajectory traj_;
  double start_time_ = 0.0;
  GripperMode gripper_mode_ = GripperMode::kOpen;
  double gripper_force_ = 20.0;
  mutable ArmVector last_tau_;
};

// One 1 kHz step: mj_step1, controller, mj_step2. `inject_nan` (fault injection, for tests of
// the divergence check) applies a NaN generalized force in this step, so that MuJoCo computes a
// NaN qacc, reports mjWARN_BADQACC and resets the state, as it does for a real divergence.
void controlStep(World& world, const Controller& controller, bool inject_nan = false);

}  // namespace graspsim::sim
