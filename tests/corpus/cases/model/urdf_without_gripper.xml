<?xml version="1.0"?>
<!--
  UR5e arm for graspsim, written for this project from Universal Robots' published DH
  parameters, the same data as models/ur5e_gripper.xml:
    d1 = 0.1625, a2 = -0.425, a3 = -0.3922, d4 = 0.1333, d5 = 0.0997, d6 = 0.0996 m,
    alpha = (pi/2, 0, 0, pi/2, -pi/2, 0), theta offsets 0.
  Link i's frame is DH frame i-1 rotated by q_i about z (the MJCF's body frames), so each joint
  origin is the fixed part Tz(d_{i-1}) Tx(a_{i-1}) Rx(alpha_{i-1}) and every axis is local z.
  flange is DH frame 6; tcp is 0.115 m beyond it along its z (centre between the gripper pads).
  Limits, masses, centres of mass and inertias are the MJCF's; velocity 3.14 rad/s, effort
  150/150/150/28/28/28 N*m. Kinematics and inertials only: the gripper and the geometry live in
  the MJCF. tests/planner/robot_model_test.cc checks that both models agree.
-->
<robot name="ur5e">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.03"/>
      <mass value="4.0"/>
      <inertia ixx="0.0061" ixy="0" ixz="0" iyy="0.0061" iyz="0" izz="0.0056"/>
    </inertial>
  </link>
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 -0.00193 0.13689"/>
      <mass value="3.761"/>
      <inertia ixx="0.0104" ixy="0" ixz="0" iyy="0.0104" iyz="0" izz="0.0068"/>
    </inertial>
  </link>
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="-0.2125 0 0.11336"/>
      <mass value="8.058"/>
      <inertia ixx="0.0118" ixy="0" ixz="0" iyy="0.1272" iyz="0" izz="0.1272"/>
    </inertial>
  </link>
  <link name="forearm_link">
    <inertial>
      <origin xyz="-0.2422 0 0.0265"/>
      <mass value="2.846"/>
      <inertia ixx="0.00228" ixy="0" ixz="0" iyy="0.0376" iyz="0" izz="0.0376"/>
    </inertial>
  </link>
  <link name="wrist_1_link">
    <inertial>
      <origin xyz="0 -0.01634 0.1315"/>
      <mass value="1.37"/>
      <inertia ixx="0.00219" ixy="0" ixz="0" iyy="0.00219" iyz="0" izz="0.0011"/>
    </inertial>
  </link>
  <link name="wrist_2_link">
    <inertial>
      <origin xyz="0 0.01634 0.0979"/>
      <mass value="1.3"/>
      <inertia ixx="0.00208" ixy="0" ixz="0" iyy="0.00208" iyz="0" izz="0.00104"/>
    </inertial>
  </link>
  <link name="wrist_3_link">
    <inertial>
      <origin xyz="0 0 0.098441"/>
      <mass value="0.365"/>
      <inertia ixx="0.000195" ixy="0" ixz="0" iyy="0.000195" iyz="0" izz="0.000292"/>
    </inertial>
  </link>
  <link name="flange"/>
  <link name="tcp"/>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185" upper="6.283185" velocity="3.14" effort="150"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.1625" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185" upper="6.283185" velocity="3.14" effort="150"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141593" upper="3.141593" velocity="3.14" effort="150"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.3922 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185" upper="6.283185" velocity="3.14" effort="28"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0 0.1333" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185" upper="6.283185" velocity="3.14" effort="28"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.0997" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185" upper="6.283185" velocity="3.14" effort="28"/>
  </joint>
  <joint name="flange_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="flange"/>
    <origin xyz="0 0 0.0996" rpy="0 0 0"/>
  </joint>
  <joint name="tcp_joint" type="fixed">
    <parent link="flange"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.115" rpy="0 0 0"/>
  </joint>
</robot>
