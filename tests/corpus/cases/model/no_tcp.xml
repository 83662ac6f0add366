<!--
  UR5e with a parallel-jaw gripper, written for graspsim and MuJoCo 2.2.

  Kinematics follow Universal Robots' published DH parameters exactly:
    d1 = 0.1625, a2 = -0.425, a3 = -0.3922, d4 = 0.1333, d5 = 0.0997, d6 = 0.0996 m,
    alpha = (pi/2, 0, 0, pi/2, -pi/2, 0), theta offsets 0.
  Body i is DH frame i-1 rotated by q_i about its z axis, so body i's pos/quat is the fixed part
  Tz(d_{i-1}) Tx(a_{i-1}) Rx(alpha_{i-1}) of the previous link and every joint axis is local z.
  Link masses are UR's (3.761, 8.058, 2.846, 1.37, 1.3, 0.365 kg); centres of mass are UR's
  published ones, moved from DH frame i into body i; inertias are those of solid cylinders of the
  link's size (diagonal, positive definite, triangle inequality holds).
  Collision geometry = visual geometry (capsules and cylinders), group 0.
  Joint velocity limit 3.14 rad/s: MJCF has no such field; trajectories respect it
  (sim/trajectory.h, kMaxJointVelocity).

  The scene composer (sim/scene.cc) includes this file and sets the base pose after compiling.
-->
<mujoco model="ur5e_gripper">
  <compiler angle="radian"/>

  <default>
    <default class="ur5e">
      <joint type="hinge" axis="0 0 1" limited="true" range="-6.283185 6.283185" armature="0.1"
             damping="0" frictionloss="0"/>
      <geom type="cylinder" contype="1" conaffinity="1" condim="3" friction="0.8 0.005 0.0001"
            rgba="0.62 0.66 0.70 1" group="0"/>
      <motor ctrllimited="true" gear="1"/>
    </default>
    <default class="gripper">
      <geom type="box" contype="1" conaffinity="1" condim="3" rgba="0.15 0.15 0.17 1" group="0"/>
      <!-- Stiff limits: the grip force must not push a finger past its stroke (sim/scene.cc
           makes any robot's finger limits these). -->
      <joint type="slide" limited="true" range="0 0.0425" damping="100" armature="0.01"
             solreflimit="0.002 1" solimplimit="0.99 0.999 0.001"/>
      <!-- Finger pads: torsional friction (condim 4), stiff contact so that a held object does
           not creep; tuned in tests/sim/gripper_test.cc. -->
      <default class="pad">
        <geom condim="4" friction="1.0 0.01 0.001" solref="0.002 1" solimp="0.95 0.99 0.001"
              priority="1" rgba="0.25 0.25 0.28 1"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="base_link" childclass="ur5e">
      <inertial pos="0 0 0.03" mass="4.0" diaginertia="0.0061 0.0061 0.0056"/>
      <geom name="base_link" fromto="0 0 0 0 0 0.086" size="0.075"/>

      <body name="shoulder_link">
        <joint name="shoulder_pan_joint" range="-6.283185 6.283185"/>
        <inertial pos="0 -0.00193 0.13689" mass="3.761" diaginertia="0.0104 0.0104 0.0068"/>
        <geom name="shoulder_link" fromto="0 0 0.09 0 0 0.16" size="0.06"/>

        <body name="upper_arm_link" pos="0 0 0.1625" quat="0.70710678 0.70710678 0 0">
          <joint name="shoulder_lift_joint" range="-6.283185 6.283185"/>
          <inertial pos="-0.2125 0 0.11336" mass="8.058" diaginertia="0.0118 0.1272 0.1272"/>
          <geom name="shoulder_housing" fromto="0 0 -0.065 0 0 0.19" size="0.06"/>
          <geom name="upper_arm" type="capsule" fromto="-0.06 0 0.138 -0.37 0 0.138" size="0.054"/>

          <body name="forearm_link" pos="-0.425 0 0">
            <joint name="elbow_joint" range="-3.141593 3.141593"/>
            <inertial pos="-0.2422 0 0.0265" mass="2.846" diaginertia="0.00228 0.0376 0.0376"/>
            <geom name="elbow_housing" fromto="0 0 -0.03 0 0 0.19" size="0.05"/>
            <geom name="forearm" type="capsule" fromto="-0.06 0 0.01 -0.3922 0 0.01" size="0.038"/>

            <body name="wrist_1_link" pos="-0.3922 0 0">
              <joint name="wrist_1_joint" range="-6.283185 6.283185"/>
              <inertial pos="0 -0.01634 0.1315" mass="1.37" diaginertia="0.00219 0.00219 0.0011"/>
              <geom name="wrist_1_link" fromto="0 0 0 0 0 0.17" size="0.04"/>

              <body name="wrist_2_link" pos="0 0 0.1333" quat="0.70710678 0.70710678 0 0">
                <joint name="wrist_2_joint" range="-6.283185 6.283185"/>
                <inertial pos="0 0.01634 0.0979" mass="1.3" diaginertia="0.00208 0.00208 0.00104"/>
                <geom name="wrist_2_link" fromto="0 0 0.04 0 0 0.135" size="0.04"/>

                <body name="wrist_3_link" pos="0 0 0.0997" quat="0.70710678 -0.70710678 0 0">
                  <joint name="wrist_3_joint" range="-6.283185 6.283185"/>
                  <inertial pos="0 0 0.098441" mass="0.365" diaginertia="0.000195 0.000195 0.000292"/>
                  <geom name="wrist_3_link" fromto="0 0 0.045 0 0 0.0946" size="0.038"/>
                  <site name="flange" pos="0 0 0.0996" size="0.005" rgba="0 0 1 1" group="3"/>

                  <!-- Gripper: z is the tool axis; the fingers slide along +-y. -->
                  <body name="gripper_base" pos="0 0 0.0996" childclass="gripper">
                    <inertial pos="0 0 0.04" mass="0.5" diaginertia="0.00091 0.00031 0.00081"/>
                    <geom name="gripper_coupling" type="cylinder" fromto="0 0 0 0 0 0.03" size="0.038"/>
                    <geom name="gripper_palm" pos="0 0 0.05" size="0.025 0.065 0.02"/>
                    <!-- TCP: centre between the pads, 0.115 m from the flange. -->
                    <site name="tool" pos="0 0 0.115" size="0.004" rgba="1 0 0 1" group="3"/>

                    <body name="finger_left" pos="0 0 0.07">
                      <joint name="finger_left_joint" axis="0 1 0"/>
                      <inertial pos="0 0.01 0.04" mass="0.05" diaginertia="2e-5 2e-5 5e-6"/>
                      <geom name="finger_left" pos="0 0.011 0.035" size="0.011 0.005 0.035"/>
                      <geom name="finger_left_pad" class="pad" pos="0 0.003 0.045" size="0.011 0.003 0.0175"/>
                    </body>
                    <body name="finger_right" pos="0 0 0.07">
                      <joint name="finger_right_joint" axis="0 -1 0"/>
                      <inertial pos="0 -0.01 0.04" mass="0.05" diaginertia="2e-5 2e-5 5e-6"/>
                      <geom name="finger_right" pos="0 -0.011 0.035" size="0.011 0.005 0.035"/>
                      <geom name="finger_right_pad" class="pad" pos="0 -0.003 0.045" size="0.011 0.003 0.0175"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <!-- The wrist housings are modelled as full cylinders; on the real arm they clear each other. -->
    <exclude body1="wrist_1_link" body2="wrist_3_link"/>
    <exclude body1="finger_left" body2="finger_right"/>
  </contact>

  <tendon>
    <!-- Length = opening between the pads (each finger joint is its pad's offset from the TCP). -->
    <fixed name="gripper_width">
      <joint joint="finger_left_joint" coef="1"/>
      <joint joint="finger_right_joint" coef="1"/>
    </fixed>
  </tendon>

  <equality>
    <!-- Parallel jaw: the fingers move symmetrically. -->
    <joint name="finger_coupling" joint1="finger_right_joint" joint2="finger_left_joint"
           polycoef="0 1 0 0 0" solref="0.005 1"/>
  </equality>

  <actuator>
    <motor name="shoulder_pan" joint="shoulder_pan_joint" class="ur5e" ctrlrange="-150 150"/>
    <motor name="shoulder_lift" joint="shoulder_lift_joint" class="ur5e" ctrlrange="-150 150"/>
    <motor name="elbow" joint="elbow_joint" class="ur5e" ctrlrange="-150 150"/>
    <motor name="wrist_1" joint="wrist_1_joint" class="ur5e" ctrlrange="-28 28"/>
    <motor name="wrist_2" joint="wrist_2_joint" class="ur5e" ctrlrange="-28 28"/>
    <motor name="wrist_3" joint="wrist_3_joint" class="ur5e" ctrlrange="-28 28"/>
    <!-- Force on each finger, N: negative closes. Limited to 100 N. -->
    <motor name="gripper" tendon="gripper_width" ctrllimited="true" ctrlrange="-100 100"/>
  </actuator>
</mujoco>
