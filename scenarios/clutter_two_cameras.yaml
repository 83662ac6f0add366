# scenarios/clutter.yaml seen by two cameras, the front one and one from the robot's right, their
# clouds fused in the world frame (perception.fuse_cameras): an obstacle that hides the can from
# one camera rarely hides it from both, and a cylinder seen from two sides is fitted on more of
# its surface.
name: clutter_two_cameras
seed: 1

robot:
  model: ../models/ur5e_gripper.xml   # relative to this file
  base: {position: [0, 0, 0], yaw_deg: 180}   # the UR base frame faces -x; turn it to the table
  home: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]   # rad, shoulder_pan .. wrist_3

gripper:
  grip_force: 40      # N per finger
  open_force: 20      # N

table:
  size: [1.1, 1.2]    # x, y extent, m
  center: [0.35, 0.0] # world x, y of the top's centre, m
  height: 0.0         # world z of the top, m

objects:
  - name: can                 # the target
    shape: cylinder
    radius: {uniform: [0.025, 0.040]}
    height: {uniform: [0.08, 0.15]}
    mass: {uniform: [0.2, 0.4]}
    friction: {uniform: [0.8, 1.2]}
    position: [{uniform: [0.45, 0.60]}, {uniform: [-0.10, 0.10]}]   # base centre on the table
    yaw_deg: {uniform: [0, 360]}
    color: [0.85, 0.25, 0.20, 1.0]
  # Obstacles. `count: [lo, hi]` draws the number of copies per episode; they are named
  # cylinder_obstacle_1, _2 .. and box_obstacle_1, _2 ..
  - name: cylinder_obstacle
    count: [1, 2]
    shape: cylinder
    radius: {uniform: [0.025, 0.045]}
    height: {uniform: [0.08, 0.18]}
    mass: {uniform: [0.2, 0.5]}
    position: [{uniform: [0.30, 0.70]}, {uniform: [-0.30, 0.30]}]
    yaw_deg: {uniform: [0, 360]}
    color: [0.20, 0.45, 0.80, 1.0]
  - name: box_obstacle
    count: [1, 2]
    shape: box
    size: [{uniform: [0.04, 0.08]}, {uniform: [0.04, 0.08]}, {uniform: [0.05, 0.15]}]   # x, y, z
    mass: {uniform: [0.2, 0.5]}
    position: [{uniform: [0.30, 0.70]}, {uniform: [-0.30, 0.30]}]
    yaw_deg: {uniform: [0, 360]}
    color: [0.30, 0.70, 0.30, 1.0]

cameras:
  - name: front
    resolution: [640, 480]
    fovy_deg: 58
    position: [1.1, 0.0, 0.65]
    look_at: [0.45, 0.0, 0.0]
    near: 0.1
    far: 3.0
    noise: {depth_sigma: 0.0, dropout: 0.0}

  - name: right
    resolution: [640, 480]
    fovy_deg: 58
    position: [0.5, -0.95, 0.6]
    look_at: [0.5, 0.0, 0.0]
    near: 0.1
    far: 3.0
    noise: {depth_sigma: 0.0, dropout: 0.0}

perception:
  fuse_cameras: true   # every look captures both cameras; perception runs on the fused cloud

# What the stage machine is asked to do (sim/scenario.h, TaskSpec).
task:
  type: pick          # grasp the target, lift it and hold it
  target: can         # the object to grasp: a name in objects (one without a count)
  approach: {min: 0.10, max: 0.15}   # pre-grasp stand-off along the approach direction, m
  lift: 0.15          # lift height after grasping, m
  hold: 2.0           # s to hold the target up after lifting
  retries: 2          # re-perceive and re-plan this often after a failed execution
  planning_timeout_s: 10   # wall-clock budget of one plan, s

success:
  min_lift: 0.10      # m
  max_slip: 0.005     # m, target motion relative to the TCP during lift and hold

budgets:
  sim_time_s: 30
  wall_time_s: 120
