// Forward kinematics and the geometric Jacobian of a RobotModel. Eigen types of fixed capacity
// only (kMaxArmDof joints): nothing here allocates, so it can run in planning and control loops.
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "planner/robot_model.h"

namespace graspsim::planner {

// Every frame of the chain in the world for one configuration.
struct ChainPoses {
  std::array<Eigen::Isometry3d, kMaxArmDof> X_WJ;  // joint i's frame (= its link's) at q_i, i < dof
  Eigen::Isometry3d X_WF;                       // flange
  Eigen::Isometry3d X_WT;                       // TCP
};

// Rows 0-2: linear velocity of the TCP point, rows 3-5: angular velocity, both in world
// coordinates, per unit joint velocity (MuJoCo's mj_jacSite jacp over jacr); a column per joint.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxArmDof>;

ChainPoses forwardKinematics(const RobotModel& model, const ArmVector& q);
Eigen::Isometry3d flangePose(const RobotModel& model, const ArmVector& q);  // X_WF
Eigen::Isometry3d tcpPose(const RobotModel& model, const ArmVector& q);     // X_WT
Jacobian tcpJacobian(const RobotModel& model, const ChainPoses& poses);
Jacobian tcpJacobian(const RobotModel& model, const ArmVector& q);

}  // namespace graspsim::planner
