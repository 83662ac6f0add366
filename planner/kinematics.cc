#include "planner/kinematics.h"

namespace graspsim::planner {
namespace {

// Frame of joint i at angle q_i in the world, given the previous frame X_WP.
Eigen::Isometry3d jointPose(const Eigen::Isometry3d& X_WP, const RevoluteJoint& joint, double q) {
  Eigen::Isometry3d X_WJ = X_WP * joint.X_PJ;
  X_WJ.linear() = X_WJ.linear() * Eigen::AngleAxisd(q, joint.axis_J).toRotationMatrix();
  return X_WJ;
}

Eigen::Isometry3d lastJointPose(const RobotModel& model, const ArmVector& q) {
  Eigen::Isometry3d X_WJ = model.X_WB;
  for (int i = 0; i < model.dof(); ++i) X_WJ = jointPose(X_WJ, model.joints[i], q[i]);
  return X_WJ;
}

}  // namespace

ChainPoses forwardKinematics(const RobotModel& model, const ArmVector& q) {
  ChainPoses poses;
  Eigen::Isometry3d X_WJ = model.X_WB;
  for (int i = 0; i < model.dof(); ++i) {
    X_WJ = jointPose(X_WJ, model.joints[i], q[i]);
    poses.X_WJ[i] = X_WJ;
  }
  poses.X_WF = X_WJ * model.X_JF;
  poses.X_WT = poses.X_WF * model.X_FT;
  return poses;
}

Eigen::Isometry3d flangePose(const RobotModel& model, const ArmVector& q) {
  return lastJointPose(model, q) * model.X_JF;
}

Eigen::Isometry3d tcpPose(const RobotModel& model, const ArmVector& q) {
  return lastJointPose(model, q) * (model.X_JF * model.X_FT);
}

Jacobian tcpJacobian(const RobotModel& model, const ChainPoses& poses) {
  Jacobian J_W(6, model.dof());
  const Eigen::Vector3d p_WT = poses.X_WT.translation();
  for (int i = 0; i < model.dof(); ++i) {
    // The axis passes through the joint frame's origin.
    const Eigen::Vector3d axis_W = poses.X_WJ[i].linear() * model.joints[i].axis_J;
    J_W.block<3, 1>(0, i) = axis_W.cross(p_WT - poses.X_WJ[i].translation());
    J_W.block<3, 1>(3, i) = axis_W;
  }
  return J_W;
}

Jacobian tcpJacobian(const RobotModel& model, const ArmVector& q) {
  return tcpJacobian(model, forwardKinematics(model, q));
}

}  // namespace graspsim::planner
