// robot_files/urdf_to_mjcf on a small URDF written here, whose every number is known: the MJCF
// it gives compiles in MuJoCo, and the compiled model has the URDF's frames, joint axes, limits,
// masses and inertias, plus the documented defaults (armature, damping, motors, the gripper
// drive, the pads' contact). (robot_file_test converts the bundled UR5e URDF and checks the
// episode-level results; this checks the conversion's numbers.)
#include "robot_files/urdf_to_mjcf.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "support/files.h"

namespace graspsim::robot_files {
namespace {

// A base, three moving links (a revolute with damping and a turned inertial, a prismatic along a
// slanted axis, a continuous), a fixed tool without an inertial that has a visual, and two finger
// slides named as graspsim's defaults (robot.names), whose collision geoms are the pads.
constexpr const char* kUrdf = R"(<?xml version="1.0"?>
<robot name="tiny">
  <link name="base_link">
    <inertial><origin xyz="0 0 0.05"/><mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="pan" type="revolute">
    <parent link="base_link"/><child link="upper"/>
    <origin xyz="0 0 0.1" rpy="0.2 -0.4 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.5" effort="50" velocity="2"/>
    <dynamics damping="0.7"/>
  </joint>
  <link name="upper">
    <inertial><origin xyz="0.01 0.02 0.03" rpy="0.3 -0.2 0.1"/><mass value="1.5"/>
      <inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.025" iyz="0.003" izz="0.03"/></inertial>
    <collision><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.03" length="0.2"/></geometry></collision>
  </link>
  <joint name="reach" type="prismatic">
    <parent link="upper"/><child link="slider"/>
    <origin xyz="0.05 0 0.2" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-0.1" upper="0.2" effort="30" velocity="1"/>
  </joint>
  <link name="slider">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <joint name="spin" type="continuous">
    <parent link="slider"/><child link="wrist"/>
    <origin xyz="0 0 0.05"/>
    <axis xyz="1 0 0"/>
    <limit effort="10" velocity="3"/>
  </joint>
  <link name="wrist">
    <inertial><mass value="0.3"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
    <collision><geometry><box size="0.02 0.04 0.06"/></geometry></collision>
  </link>
  <joint name="tool_mount" type="fixed">
    <parent link="wrist"/><child link="tool"/>
    <origin xyz="0 0 0.03"/>
  </joint>
  <link name="tool">
    <visual><geometry><box size="0.02 0.02 0.02"/></geometry></visual>
    <collision><geometry><box size="0.02 0.02 0.02"/></geometry></collision>
  </link>
  <joint name="finger_left_joint" type="prismatic">
    <parent link="tool"/><child link="finger_left"/>
    <origin xyz="0 0 0.02"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="100" velocity="0.1"/>
  </joint>
  <link name="finger_left">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
    <collision name="finger_left_pad"><origin xyz="0 0.003 0.02"/><geometry><box size="0.02 0.006 0.035"/></geometry></collision>
  </link>
  <joint name="finger_right_joint" type="prismatic">
    <parent link="tool"/><child link="finger_right"/>
    <origin xyz="0 0 0.02"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="100" velocity="0.1"/>
  </joint>
  <link name="finger_right">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
    <collision name="finger_right_pad"><origin xyz="0 -0.003 0.02"/><geometry><box size="0.02 0.006 0.035"/></geometry></collision>
  </link>
</robot>
)";

// URDF's rpy: fixed-axis roll about x, then pitch about y, then yaw about z.
Eigen::Matrix3d rpy(double r, double p, double y) {
  return (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Matrix3d fromQuat(const mjtNum* q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix(); }

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;

class UrdfToMjcfTest : public graspsim::testing::TempDirTest {
 protected:
  scenario::RobotSpec spec(const std::string& urdf) const {
    scenario::RobotSpec robot;
    robot.model = write("tiny.urdf", urdf);
    return robot;
  }

  // The converted URDF compiled by MuJoCo (a test failure, and null, when it does not compile).
  ModelPtr compile(const std::string& urdf) {
    notes_.clear();
    mjcf_ = urdfToMjcf(spec(urdf), notes_);
    const std::string path = write("tiny.xml", mjcf_);
    char error[1000] = "";
    ModelPtr m(mj_loadXML(path.c_str(), nullptr, error, sizeof error));
    EXPECT_NE(m, nullptr) << error << "\n" << mjcf_;
    return m;
  }

  static int id(const mjModel* m, mjtObj type, const char* name) {
    const int i = mj_name2id(m, type, name);
    EXPECT_GE(i, 0) << name;
    return i;
  }

  std::vector<std::string> notes_;
  std::string mjcf_;
};

TEST_F(UrdfToMjcfTest, JointsKeepTheirTypeAxisLimitsAndFrames) {
  const ModelPtr model = compile(kUrdf);
  ASSERT_NE(model, nullptr);
  const mjModel* m = model.get();
  EXPECT_EQ(m->njnt, 5);  // the fixed joint welds
  const int pan = id(m, mjOBJ_JOINT, "pan"), reach = id(m, mjOBJ_JOINT, "reach"), spin = id(m, mjOBJ_JOINT, "spin");
  EXPECT_EQ(m->jnt_type[pan], mjJNT_HINGE);
  EXPECT_EQ(m->jnt_type[reach], mjJNT_SLIDE);
  EXPECT_EQ(m->jnt_type[spin], mjJNT_HINGE);
  EXPECT_EQ(m->jnt_type[id(m, mjOBJ_JOINT, "finger_left_joint")], mjJNT_SLIDE);
  EXPECT_EQ(Eigen::Vector3d(m->jnt_axis + 3 * reach), Eigen::Vector3d(0, 0.6, 0.8));
  EXPECT_EQ(Eigen::Vector3d(m->jnt_axis + 3 * spin), Eigen::Vector3d(1, 0, 0));
  EXPECT_TRUE(m->jnt_limited[pan]);
  EXPECT_EQ(m->jnt_range[2 * pan], -2.0);
  EXPECT_EQ(m->jnt_range[2 * pan + 1], 2.5);
  EXPECT_TRUE(m->jnt_limited[reach]);
  EXPECT_EQ(m->jnt_range[2 * reach], -0.1);
  EXPECT_EQ(m->jnt_range[2 * reach + 1], 0.2);
  EXPECT_FALSE(m->jnt_limited[spin]) << "a continuous joint turns without limits";
  // Each link's body sits at its joint's origin in the parent link.
  const int upper = id(m, mjOBJ_BODY, "upper"), slider = id(m, mjOBJ_BODY, "slider");
  EXPECT_TRUE(Eigen::Vector3d(m->body_pos + 3 * upper).isApprox(Eigen::Vector3d(0, 0, 0.1)));
  EXPECT_TRUE(fromQuat(m->body_quat + 4 * upper).isApprox(rpy(0.2, -0.4, 0.3), 1e-12));
  EXPECT_TRUE(Eigen::Vector3d(m->body_pos + 3 * slider).isApprox(Eigen::Vector3d(0.05, 0, 0.2)));
  EXPECT_TRUE(fromQuat(m->body_quat + 4 * slider).isApprox(rpy(1.5707963267948966, 0, 0), 1e-12));
  EXPECT_EQ(m->body_jntnum[id(m, mjOBJ_BODY, "tool")], 0);
  EXPECT_EQ(m->body_parentid[id(m, mjOBJ_BODY, "tool")], id(m, mjOBJ_BODY, "wrist"));
}

// Moving the joints moves the links as the URDF's kinematics say: the prismatic joint along its
// axis in the joint frame, the revolute about its own.
TEST_F(UrdfToMjcfTest, TheCompiledKinematicsAreTheUrdfs) {
  const ModelPtr model = compile(kUrdf);
  ASSERT_NE(model, nullptr);
  const mjModel* m = model.get();
  std::unique_ptr<mjData, void (*)(mjData*)> data(mj_makeData(m), mj_deleteData);
  mjData* d = data.get();
  const int pan = id(m, mjOBJ_JOINT, "pan"), reach = id(m, mjOBJ_JOINT, "reach");
  const int wrist = id(m, mjOBJ_BODY, "wrist");
  const double q_pan = 0.4, q_reach = 0.15;
  d->qpos[m->jnt_qposadr[pan]] = q_pan;
  d->qpos[m->jnt_qposadr[reach]] = q_reach;
  mj_forward(m, d);
  // By hand from the URDF: the root at the world origin, then each joint's origin and motion.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(Eigen::Vector3d(0, 0, 0.1)).rotate(rpy(0.2, -0.4, 0.3));
  X.rotate(Eigen::AngleAxisd(q_pan, Eigen::Vector3d::UnitZ()));
  X.translate(Eigen::Vector3d(0.05, 0, 0.2)).rotate(rpy(1.5707963267948966, 0, 0));
  X.translate(q_reach * Eigen::Vector3d(0, 0.6, 0.8));
  X.translate(Eigen::Vector3d(0, 0, 0.05));
  EXPECT_LT((Eigen::Vector3d(d->xpos + 3 * wrist) - X.translation()).norm(), 1e-12);
  Eigen::Matrix3d R;
  for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = d->xmat[9 * wrist + i];
  EXPECT_TRUE(R.isApprox(X.linear(), 1e-12));
}

TEST_F(UrdfToMjcfTest, MassesAndInertiasAreTheUrdfsInTheLinkFrame) {
  const ModelPtr model = compile(kUrdf);
  ASSERT_NE(model, nullptr);
  const mjModel* m = model.get();
  const int upper = id(m, mjOBJ_BODY, "upper");
  EXPECT_DOUBLE_EQ(m->body_mass[upper], 1.5);
  EXPECT_TRUE(Eigen::Vector3d(m->body_ipos + 3 * upper).isApprox(Eigen::Vector3d(0.01, 0.02, 0.03), 1e-12));
  // MuJoCo diagonalizes: the principal moments in the frame body_iquat. Put back together in the
  // link frame, it is the URDF's tensor turned from its inertial frame: R I R^T.
  Eigen::Matrix3d I;
  I << 0.02, 0.001, -0.002, 0.001, 0.025, 0.003, -0.002, 0.003, 0.03;
  const Eigen::Matrix3d want = rpy(0.3, -0.2, 0.1) * I * rpy(0.3, -0.2, 0.1).transpose();
  const Eigen::Matrix3d Ri = fromQuat(m->body_iquat + 4 * upper);
  const Eigen::Matrix3d got = Ri * Eigen::Vector3d(m->body_inertia + 3 * upper).asDiagonal() * Ri.transpose();
  EXPECT_LT((got - want).norm(), 1e-9) << got << "\nwant\n" << want;
  EXPECT_DOUBLE_EQ(m->body_mass[id(m, mjOBJ_BODY, "slider")], 0.5);
  EXPECT_DOUBLE_EQ(m->body_mass[id(m, mjOBJ_BODY, "base_link")], 2.0);
  // The fixed tool has no inertial: MuJoCo's estimate from its collision box (2 cm, water's
  // density); its visual box adds nothing.
  EXPECT_NEAR(m->body_mass[id(m, mjOBJ_BODY, "tool")], 0.02 * 0.02 * 0.02 * 1000, 1e-12);
}

TEST_F(UrdfToMjcfTest, ActuatedJointsGetTorqueMotorsArmatureAndDamping) {
  const ModelPtr model = compile(kUrdf);
  ASSERT_NE(model, nullptr);
  const mjModel* m = model.get();
  struct Want {
    const char* joint;
    double effort, armature, damping;
  };
  for (const Want& w : {Want{"pan", 50, 0.1, 0.7}, Want{"reach", 30, 0.01, 0.0}, Want{"spin", 10, 0.1, 0.0}}) {
    SCOPED_TRACE(w.joint);
    const int j = id(m, mjOBJ_JOINT, w.joint), a = id(m, mjOBJ_ACTUATOR, w.joint);
    ASSERT_GE(a, 0);
    EXPECT_EQ(m->actuator_trntype[a], mjTRN_JOINT);
    EXPECT_EQ(m->actuator_trnid[2 * a], j);
    EXPECT_EQ(m->actuator_gainprm[a * mjNGAIN], 1.0);  // a motor: ctrl is the torque
    EXPECT_EQ(m->actuator_biastype[a], mjBIAS_NONE);
    EXPECT_TRUE(m->actuator_ctrllimited[a]);
    EXPECT_EQ(m->actuator_ctrlrange[2 * a], -w.effort);
    EXPECT_EQ(m->actuator_ctrlrange[2 * a + 1], w.effort);
    EXPECT_EQ(m->dof_armature[m->jnt_dofadr[j]], w.armature);
    EXPECT_EQ(m->dof_damping[m->jnt_dofadr[j]], w.damping);
  }
  // One note per moving joint, naming it and what was filled in.
  int joint_notes = 0;
  for (const std::string& n : notes_) joint_notes += n.find(": note: joint '") != std::string::npos;
  EXPECT_EQ(joint_notes, 5);
  bool pan_noted = false;
  for (const std::string& n : notes_) {
    pan_noted |= n.find(
                     "tiny.urdf: note: joint 'pan': armature 0.1 kg m^2 (URDF has none), damping 0.7 (its "
                     "<dynamics>)") != std::string::npos;
  }
  EXPECT_TRUE(pan_noted) << ::testing::PrintToString(notes_);
}

// The two finger joints of robot.names get graspsim's gripper drive instead of motors: one force
// motor on the tendon of their sum, an equality that makes them move together, finger damping,
// and the pads' contact on the named collision geoms.
TEST_F(UrdfToMjcfTest, TheNamedFingersGetTheGripperDriveAndThePadsTheirContact) {
  const ModelPtr model = compile(kUrdf);
  ASSERT_NE(model, nullptr);
  const mjModel* m = model.get();
  const int left = id(m, mjOBJ_JOINT, "finger_left_joint"), right = id(m, mjOBJ_JOINT, "finger_right_joint");
  EXPECT_EQ(m->nu, 4);  // pan, reach, spin and the gripper: no motor of a finger's own
  const int gripper = id(m, mjOBJ_ACTUATOR, "gripper");
  ASSERT_GE(gripper, 0);
  EXPECT_EQ(m->actuator_trntype[gripper], mjTRN_TENDON);
  const int tendon = m->actuator_trnid[2 * gripper];
  ASSERT_EQ(m->tendon_num[tendon], 2);
  for (int k = 0; k < 2; ++k) {
    const int w = m->tendon_adr[tendon] + k;
    EXPECT_EQ(m->wrap_type[w], mjWRAP_JOINT);
    EXPECT_EQ(m->wrap_prm[w], 1.0);  // coefficient: the opening is the fingers' sum
  }
  EXPECT_EQ(std::set<int>({m->wrap_objid[m->tendon_adr[tendon]], m->wrap_objid[m->tendon_adr[tendon] + 1]}),
            std::set<int>({left, right}));
  EXPECT_EQ(m->actuator_ctrlrange[2 * gripper], -100.0);
  EXPECT_EQ(m->actuator_ctrlrange[2 * gripper + 1], 100.0);
  ASSERT_EQ(m->neq, 1);
  EXPECT_EQ(m->eq_type[0], mjEQ_JOINT);
  EXPECT_EQ(std::set<int>({m->eq_obj1id[0], m->eq_obj2id[0]}), std::set<int>({left, right}));
  EXPECT_EQ(m->eq_data[1], 1.0);  // q1 = q2: the polynomial's linear coefficient, nothing else
  EXPECT_EQ(m->eq_data[0], 0.0);
  for (int j : {left, right}) {
    EXPECT_EQ(m->dof_damping[m->jnt_dofadr[j]], 100.0);
    EXPECT_EQ(m->dof_armature[m->jnt_dofadr[j]], 0.01);
  }
  for (const char* pad : {"finger_left_pad", "finger_right_pad"}) {
    const int g = id(m, mjOBJ_GEOM, pad);
    EXPECT_EQ(m->geom_condim[g], 4) << pad;
    EXPECT_EQ(m->geom_priority[g], 1) << pad;
    EXPECT_EQ(m->geom_friction[3 * g], 1.0) << pad;
  }
  // The fingers move together in the simulation: a force on the tendon opens both equally.
  std::unique_ptr<mjData, void (*)(mjData*)> data(mj_makeData(m), mj_deleteData);
  mjData* d = data.get();
  d->ctrl[gripper] = 20;
  for (int k = 0; k < 300; ++k) mj_step(m, d);
  const double ql = d->qpos[m->jnt_qposadr[left]], qr = d->qpos[m->jnt_qposadr[right]];
  EXPECT_GT(ql, 0.01);
  EXPECT_NEAR(ql, qr, 1e-3);
}

// Collision geometry is what collides, with the URDF's sizes; a visual is drawn and has no mass or
// contacts; a link's collision geoms are hidden when it has a visual.
TEST_F(UrdfToMjcfTest, CollisionGeomsKeepTheirSizesAndVisualsTouchNothing) {
  const ModelPtr model = compile(kUrdf);
  ASSERT_NE(model, nullptr);
  const mjModel* m = model.get();
  const auto geomOf = [&](const char* body, int type) {
    const int b = id(m, mjOBJ_BODY, body);
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] == b && m->geom_type[g] == type && m->geom_contype[g] != 0) return g;
    }
    ADD_FAILURE() << "no colliding geom of type " << type << " in " << body;
    return 0;
  };
  const int cyl = geomOf("upper", mjGEOM_CYLINDER);
  EXPECT_TRUE(Eigen::Vector2d(m->geom_size[3 * cyl], m->geom_size[3 * cyl + 1]).isApprox(Eigen::Vector2d(0.03, 0.1)));
  EXPECT_TRUE(Eigen::Vector3d(m->geom_pos + 3 * cyl).isApprox(Eigen::Vector3d(0, 0, 0.1)));
  const int box = geomOf("wrist", mjGEOM_BOX);
  EXPECT_TRUE(Eigen::Vector3d(m->geom_size + 3 * box).isApprox(Eigen::Vector3d(0.01, 0.02, 0.03)));
  EXPECT_EQ(m->geom_size[3 * geomOf("slider", mjGEOM_SPHERE)], 0.04);
  EXPECT_EQ(m->geom_group[box], 0);  // no visual: the collision geom is what is seen
  const int tool = id(m, mjOBJ_BODY, "tool");
  int visuals = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != tool) continue;
    if (m->geom_contype[g] == 0) {
      ++visuals;
      EXPECT_EQ(m->geom_conaffinity[g], 0);
      EXPECT_EQ(m->geom_group[g], 1);
    } else {
      EXPECT_EQ(m->geom_group[g], 3);  // hidden: the visual is drawn instead
    }
  }
  EXPECT_EQ(visuals, 1);
}

TEST_F(UrdfToMjcfTest, AFloatingJointAndALintErrorAreRefusedNamingTheFile) {
  std::string floating = kUrdf;
  floating.replace(floating.find("type=\"continuous\""), 17, "type=\"floating\"");
  std::vector<std::string> notes;
  try {
    urdfToMjcf(spec(floating), notes);
    FAIL() << "a floating joint converted";
  } catch (const RobotFileError& e) {
    EXPECT_NE(std::string(e.what()).find("tiny.urdf: error: joint 'spin' is floating or planar"), std::string::npos)
        << e.what();
  }
  std::string no_effort = kUrdf;
  no_effort.replace(no_effort.find(" effort=\"30\""), 12, "");
  try {
    urdfToMjcf(spec(no_effort), notes);
    FAIL() << "a joint without an effort converted";
  } catch (const RobotFileError& e) {
    // At its line: the reach joint's <limit> is line 24 of kUrdf.
    EXPECT_NE(std::string(e.what()).find("tiny.urdf:24: error: joint 'reach' has a zero or missing effort"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace graspsim::robot_files
