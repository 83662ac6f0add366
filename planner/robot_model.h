// The arm as the planner sees it: a serial chain of six or seven revolute joints with limits, a
// flange and a TCP, independent of MuJoCo once built. Built from the compiled scene (the model the
// simulation runs) or from a URDF (the model a real robot ships with); both give the same
// kinematics for the bundled UR5e (tests/planner/robot_model_test.cc).
#pragma once

#include <Eigen/Geometry>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/scene.h"
#include "sim/trajectory.h"

namespace graspsim::planner {

using sim::ArmVector;
using scenario::kMaxArmDof;
using scenario::kMinArmDof;

class RobotModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One revolute joint. Its frame J at angle q is X_PJ * rotation(axis_J, q), where P is the
// previous joint's frame (or the base frame for the first joint); the frame J is also the frame
// of the link the joint moves (URDF's convention, and MuJoCo's for a joint at its body origin).
struct RevoluteJoint {
  std::string name;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  // at q = 0
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitZ();       // unit vector in J
};

struct RobotModel {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // base in the world
  std::vector<RevoluteJoint> joints;                       // from the base out; dof() of them
  Eigen::Isometry3d X_JF = Eigen::Isometry3d::Identity();  // flange in the last joint's frame
  Eigen::Isometry3d X_FT = Eigen::Isometry3d::Identity();  // TCP in the flange
  ArmVector lower_limits, upper_limits;                    // rad
  ArmVector velocity_limits, acceleration_limits;          // rad/s, rad/s^2

  RobotModel() { setDof(6); }
  int dof() const { return static_cast<int>(joints.size()); }
  // n joints about z at the previous frame, limits +-2 pi and graspsim's velocity and
  // acceleration limits (sim/trajectory.h).
  void setDof(int n) {
    joints.assign(n, RevoluteJoint{});
    lower_limits = ArmVector::Constant(n, -2 * std::numbers::pi);
    upper_limits = ArmVector::Constant(n, 2 * std::numbers::pi);
    velocity_limits = ArmVector::Constant(n, sim::kMaxJointVelocity);
    acceleration_limits = ArmVector::Constant(n, sim::kMaxJointAcceleration);
  }

  // The arm joints of the scene (SceneIds::arm_dof), the base body's pose in the world and
  // the flange and tcp sites. A hinge may sit anywhere in its body, about any axis, with any
  // reference angle (q is MuJoCo's qpos). Throws RobotModelError if a joint is not a hinge or
  // shares its body, or a frame hangs off the chain through another joint.
  static RobotModel fromMujoco(const sim::Scene& scene);
  // The chain from base_link to tip_link (the TCP), which must hold six or seven revolute or
  // continuous joints (any number of fixed ones) and, after the last of them, flange_link.
  // X_WB is the identity (URDF has no world); set it to place the robot. Throws
  // RobotModelError naming the file on a missing file, a parse error or a bad chain.
  static RobotModel fromUrdf(const std::string& path, const std::string& base_link,
                             const std::string& tip_link,
                             const std::string& flange_link = "flange");

  bool withinLimits(const ArmVector& q) const {
    return (q.array() >= lower_limits.array()).all() && (q.array() <= upper_limits.array()).all();
  }
};

}  // namespace graspsim::planner
