// The robot and gripper sections: the model file, what graspsim drives in it by name, the base
// pose, the home pose, the joint gains, and the gripper's forces.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "common/source_loc.h"

namespace graspsim::scenario {

using common::SourceLoc;

// A frame on the robot: a site of the model, or a body and an offset in it (graspsim adds a
// site there when it loads the model).
struct RobotFrame {
  std::string site;  // empty when given as a body
  std::string body;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // in the body, m
};

// The arm has as many joints as robot.names.joints names: six, or seven for a redundant arm.
constexpr int kMinArmDof = 6;
constexpr int kMaxArmDof = 7;

// The parts of the robot model graspsim drives and checks, by their names in the model
// (robot.names; every default is the bundled model's name).
struct RobotNames {
  // The arm's joints from the base out, six or seven (their count is the arm's), and their
  // actuators in the same order.
  std::vector<std::string> joints = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                     "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  std::vector<std::string> actuators = {"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"};
  std::string base = "base_link";  // the body the scenario's base pose moves
  RobotFrame flange{"flange", "", Eigen::Vector3d::Zero()};
  RobotFrame tcp{"tcp", "", Eigen::Vector3d::Zero()};
  std::string gripper_body = "gripper_base";
  std::array<std::string, 2> finger_joints = {"finger_left_joint", "finger_right_joint"};
  std::array<std::string, 2> finger_bodies = {"finger_left", "finger_right"};
  std::array<std::string, 2> pads = {"finger_left_pad", "finger_right_pad"};
  std::string gripper_actuator = "gripper";
  // Where each name was given ('robot.names.joints[2]' -> its YAML place); a name not listed
  // is a default, reported at the robot section.
  std::map<std::string, SourceLoc> locs;
};

struct RobotSpec {
  std::string model;                   // absolute path to the MJCF or URDF, resolved and checked at load
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();  // world, m
  double base_yaw_deg = 0.0;
  std::vector<double> home;           // joint positions, rad, one per names.joints
  // robot.gains: the joint PD gains, one per names.joints, or both empty for the built-in ones
  // (sim::PdGains::forArm, tuned on the bundled UR5e).
  std::vector<double> kp, kd;          // N m/rad, N m s/rad
  RobotNames names;
  // package://NAME/ of a URDF model: NAME -> folder (absolute; given relative to the scenario).
  std::map<std::string, std::string> packages;
  SourceLoc loc;
  // The YAML place of a name's key (see RobotNames::locs), or of the robot section.
  const SourceLoc& locOf(const std::string& key) const {
    const auto it = names.locs.find(key);
    return it != names.locs.end() ? it->second : loc;
  }
};

struct GripperSpec {
  double grip_force = 40.0;   // closing force per finger, N (model limit about 100 N)
  double open_force = 20.0;   // opening force, N
  SourceLoc loc;
};

// The arm's base frame in the world: the scenario's base position, turned by its yaw about z.
inline Eigen::Isometry3d basePose(const RobotSpec& robot) {
  return Eigen::Translation3d(robot.base_position) *
         Eigen::AngleAxisd(robot.base_yaw_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ());
}

}  // namespace graspsim::scenario
