# Three upright cylinders side by side in front of the robot, seen by a noiseless camera: the
# perception accuracy scene (tests/cli/perceive_test.cc, bench/perception_bench.cc). Each
# object keeps to its own band of y so that none hides another from the camera.
name: three_cylinders
seed: 1

robot:
  model: ../models/ur5e_gripper.xml   # relative to this file
  base: {position: [0, 0, 0], yaw_deg: 180}   # the UR base frame faces -x; turn it to the table
  # rad, shoulder_pan .. wrist_3: the arm stands upright above its base, out of the working volume
  home: [0, -1.5708, 0, -1.5708, 0, 0]

# The table starts 25 cm in front of the robot's base, so that no robot link stands on it: the
# perception working volume is the table's x/y extent (graspsim perceive).
table:
  size: [0.7, 1.2]    # x, y extent, m
  center: [0.6, 0.0]  # world x, y of the top's centre, m
  height: 0.0         # world z of the top, m

objects:
  - name: left
    shape: cylinder
    radius: {uniform: [0.025, 0.040]}
    height: {uniform: [0.08, 0.15]}
    mass: 0.3
    position: [{uniform: [0.40, 0.60]}, {uniform: [-0.25, -0.17]}]
    yaw_deg: {uniform: [0, 360]}
    color: [0.85, 0.25, 0.20, 1.0]
  - name: middle
    shape: cylinder
    radius: {uniform: [0.025, 0.040]}
    height: {uniform: [0.08, 0.15]}
    mass: 0.3
    position: [{uniform: [0.40, 0.60]}, {uniform: [-0.04, 0.04]}]
    yaw_deg: {uniform: [0, 360]}
    color: [0.20, 0.60, 0.25, 1.0]
  - name: right
    shape: cylinder
    radius: {uniform: [0.025, 0.040]}
    height: {uniform: [0.08, 0.15]}
    mass: 0.3
    position: [{uniform: [0.40, 0.60]}, {uniform: [0.17, 0.25]}]
    yaw_deg: {uniform: [0, 360]}
    color: [0.20, 0.30, 0.85, 1.0]

cameras:
  - name: front
    resolution: [640, 480]
    fovy_deg: 58
    position: [1.1, 0.0, 0.65]
    look_at: [0.45, 0.0, 0.0]
    near: 0.1
    far: 3.0
    noise: {depth_sigma: 0.0, dropout: 0.0}

task:
  type: pick
  target: middle
