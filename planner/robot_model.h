// The arm as the planner sees it: a serial chain of six revolute joints with limits, a flange
// and a TCP, independent of MuJoCo once built. Built from the compiled scene (the model the
// simulation runs) or from a URDF (the model a real robot ships with); both give the same
// kinematics for the bundled UR5e (tests/planner/robot_model_test.cc).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <stdexcept>
#include <string>

#include "sim/scene.h"
#include "sim/trajectory.h"

namespace graspsim::planner {

constexpr int kArmDof = sim::kArmDof;
using sim::ArmVector;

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
  std::array<RevoluteJoint, kArmDof> joints;
  Eigen::Isometry3d X_JF = Eigen::Isometry3d::Identity();   // flange in the last joint's frame
  Eigen::Isometry3d X_FT = Eigen::Isometry3d::Identity();   // TCP in the flange
  ArmVector lower_limits = ArmVector::Constant(-2 * M_PI);  // rad
  ArmVector upper_limits = ArmVector::Constant(2 * M_PI);   // rad
  ArmVector velocity_limits = ArmVector::Constant(sim::kMaxJointVelocity);          // rad/s
  ArmVector acceleration_limits = ArmVector::Constant(sim::kMaxJointAcceleration);  // rad/s^2

  // The six arm joints of the scene (SceneIds::arm_dof), the base body's pose in the world and
  // the flange and tcp sites. A hinge may sit anywhere in its body, about any axis, with any
  // reference angle (q is MuJoCo's qpos). Throws RobotModelError if a joint is not a hinge or
  // shares its body, or a frame hangs off the chain through another joint.
  static RobotModel fromMujoco(const sim::Scene& scene);
  // The chain from base_link to tip_link (the TCP), which must hold exactly six revolute or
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
