#include "planner/robot_model.h"

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace graspsim::planner {
namespace {

// ---- MuJoCo ----------------------------------------------------------------------------------

Eigen::Isometry3d localPose(const mjtNum* pos, const mjtNum* quat) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  X.linear() =
      Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  return X;
}

std::string bodyName(const mjModel* m, int body) {
  const char* name = mj_id2name(m, mjOBJ_BODY, body);
  return name != nullptr ? name : "#" + std::to_string(body);
}

// Pose of body in the frame of its ancestor, through bodies without joints: the joints of body
// itself are allowed only if with_own_joint (it is then the chain joint that body's frame is
// measured after).
Eigen::Isometry3d poseInAncestor(const mjModel* m, int body, int ancestor, bool with_own_joint) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int b = body; b != ancestor; b = m->body_parentid[b]) {
    if (b == 0) {
      throw RobotModelError("robot model: body '" + bodyName(m, body) + "' is not below '" +
                            bodyName(m, ancestor) + "'");
    }
    if (m->body_jntnum[b] != 0 && !(b == body && with_own_joint)) {
      throw RobotModelError("robot model: body '" + bodyName(m, b) +
                            "' between arm joints has a joint of its own");
    }
    X = localPose(m->body_pos + 3 * b, m->body_quat + 4 * b) * X;
  }
  return X;
}

Eigen::Isometry3d sitePoseInBody(const mjModel* m, int site, int body) {
  return poseInAncestor(m, m->site_bodyid[site], body, false) *
         localPose(m->site_pos + 3 * site, m->site_quat + 4 * site);
}

void requireHinge(const mjModel* m, int joint) {
  std::string why;
  if (m->jnt_type[joint] != mjJNT_HINGE) why = "is not a hinge";
  if (m->body_jntnum[m->jnt_bodyid[joint]] != 1) why = "shares its body with another joint";
  if (!why.empty()) {
    std::string message = "robot model: joint '";
    message += mj_id2name(m, mjOBJ_JOINT, joint);
    message += "' ";
    message += why;
    throw RobotModelError(message);
  }
}

Eigen::Isometry3d translation(const mjtNum* p) {
  return Eigen::Isometry3d(Eigen::Translation3d(p[0], p[1], p[2]));
}

// ---- URDF ------------------------------------------------------------------------------------

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return X;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw RobotModelError(path + ": error: cannot open the URDF file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The joints from base_link down to tip_link, base first.
std::vector<urdf::JointConstSharedPtr> chainJoints(const urdf::ModelInterface& urdf,
                                                   const std::string& path,
                                                   const std::string& base_link,
                                                   const std::string& tip_link) {
  for (const std::string& name : {base_link, tip_link}) {
    if (urdf.getLink(name) == nullptr) {
      throw RobotModelError(path + ": error: no link named '" + name + "'");
    }
  }
  std::vector<urdf::JointConstSharedPtr> chain;
  for (urdf::LinkConstSharedPtr link = urdf.getLink(tip_link); link->name != base_link;
       link = urdf.getLink(link->parent_joint->parent_link_name)) {
    if (link->parent_joint == nullptr) {
      throw RobotModelError(path + ": error: link '" + tip_link + "' is not below '" + base_link +
                            "'");
    }
    chain.insert(chain.begin(), link->parent_joint);
  }
  return chain;
}

bool isRevolute(const urdf::Joint& joint) {
  return joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS;
}

void requireRevoluteOrFixed(const urdf::Joint& joint, const std::string& path) {
  if (!isRevolute(joint) && joint.type != urdf::Joint::FIXED) {
    throw RobotModelError(path + ": error: joint '" + joint.name +
                          "' is neither revolute, continuous nor fixed");
  }
}

void setLimits(const urdf::Joint& joint, int i, RobotModel& model) {
  const bool limited = joint.type == urdf::Joint::REVOLUTE && joint.limits != nullptr;
  const double inf = std::numeric_limits<double>::infinity();
  model.lower_limits[i] = limited ? joint.limits->lower : -inf;
  model.upper_limits[i] = limited ? joint.limits->upper : inf;
  if (joint.limits != nullptr && joint.limits->velocity > 0) {
    model.velocity_limits[i] = joint.limits->velocity;
  }
}

}  // namespace

// A MuJoCo hinge at pos p (in its body) with reference angle ref moves its body b as
// X_parent * X_b * T(p) * R(axis, q - ref) * T(-p). The chain's joint frame is that frame before
// T(-p), so X_PJ = T(-p_previous) * X_b * T(p) * R(axis, -ref) and the next body hangs at T(-p).
RobotModel RobotModel::fromMujoco(const sim::Scene& scene) {
  const mjModel* m = scene.model();
  const sim::SceneIds& ids = scene.ids();
  RobotModel model;
  model.setDof(scene.armDof());
  model.X_WB = poseInAncestor(m, ids.base_body, 0, false);
  int parent_body = ids.base_body;
  Eigen::Isometry3d X_JP = Eigen::Isometry3d::Identity();  // the parent body in its joint frame
  for (int i = 0; i < model.dof(); ++i) {
    const int joint = m->dof_jntid[ids.arm_dof[i]];
    const int body = m->jnt_bodyid[joint];
    requireHinge(m, joint);
    RevoluteJoint& out = model.joints[i];
    out.name = mj_id2name(m, mjOBJ_JOINT, joint);
    out.axis_J = Eigen::Map<const Eigen::Vector3d>(m->jnt_axis + 3 * joint).normalized();
    const double ref = m->qpos0[m->jnt_qposadr[joint]];
    out.X_PJ = X_JP * poseInAncestor(m, body, parent_body, true) * translation(m->jnt_pos + 3 * joint) *
               Eigen::AngleAxisd(-ref, out.axis_J);
    X_JP = translation(m->jnt_pos + 3 * joint).inverse();
    const bool limited = m->jnt_limited[joint] != 0;
    const double inf = std::numeric_limits<double>::infinity();
    model.lower_limits[i] = limited ? m->jnt_range[2 * joint] : -inf;
    model.upper_limits[i] = limited ? m->jnt_range[2 * joint + 1] : inf;
    parent_body = body;
  }
  model.X_JF = X_JP * sitePoseInBody(m, ids.flange_site, parent_body);
  model.X_FT = model.X_JF.inverse() * X_JP * sitePoseInBody(m, ids.tcp_site, parent_body);
  return model;
}

RobotModel RobotModel::fromUrdf(const std::string& path, const std::string& base_link,
                                const std::string& tip_link, const std::string& flange_link) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(readFile(path));
  if (urdf == nullptr) throw RobotModelError(path + ": error: not a valid URDF (urdfdom)");
  RobotModel model;
  model.setDof(kMaxArmDof);
  int revolute = 0;
  bool flange_found = false;
  // Fixed joints since the last revolute one (or the base), composed.
  Eigen::Isometry3d X_fixed = Eigen::Isometry3d::Identity();
  for (const urdf::JointConstSharedPtr& joint : chainJoints(*urdf, path, base_link, tip_link)) {
    requireRevoluteOrFixed(*joint, path);
    const Eigen::Isometry3d X_origin = toIsometry(joint->parent_to_joint_origin_transform);
    if (!isRevolute(*joint)) {
      X_fixed = X_fixed * X_origin;
    } else if (revolute == kMaxArmDof) {
      throw RobotModelError(path + ": error: more than " + std::to_string(kMaxArmDof) + " revolute joints from '" +
                            base_link + "' to '" + tip_link + "'");
    } else {
      RevoluteJoint& out = model.joints[revolute];
      out.name = joint->name;
      out.X_PJ = X_fixed * X_origin;
      out.axis_J = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z).normalized();
      setLimits(*joint, revolute, model);
      X_fixed.setIdentity();
      flange_found = false;
      ++revolute;
    }
    if (joint->child_link_name == flange_link) {
      model.X_JF = X_fixed;
      flange_found = true;
    }
  }
  if (revolute < kMinArmDof) {
    throw RobotModelError(path + ": error: " + std::to_string(revolute) + " revolute joints from '" + base_link +
                          "' to '" + tip_link + "', expected six or seven");
  }
  // The model was sized for the most joints an arm may have: keep the ones read.
  model.joints.resize(revolute);
  model.lower_limits.conservativeResize(revolute);
  model.upper_limits.conservativeResize(revolute);
  model.velocity_limits.conservativeResize(revolute);
  model.acceleration_limits.conservativeResize(revolute);
  if (!flange_found) {
    throw RobotModelError(path + ": error: no link '" + flange_link +
                          "' between the last revolute joint and '" + tip_link + "'");
  }
  model.X_FT = model.X_JF.inverse() * X_fixed;
  return model;
}

}  // namespace graspsim::planner
