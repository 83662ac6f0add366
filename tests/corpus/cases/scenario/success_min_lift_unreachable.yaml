# The bundled default scenario: one upright cylinder anywhere in the reachable part of the table,
# picked with a side grasp and lifted. Numbers may be distributions: {uniform: [lo, hi]} or
# {normal: [mean, sigma]}, drawn once per episode from the seed.
name: pick_cylinder
seed: 1

robot:
  model: ../../../../models/ur5e_gripper.xml   # relative to this file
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
  - name: can
    shape: cylinder
    radius: {uniform: [0.025, 0.040]}
    height: {uniform: [0.08, 0.15]}
    mass: {uniform: [0.2, 0.4]}
    friction: {uniform: [0.8, 1.2]}   # sliding, of its contacts with the pads and the table
    position: [{uniform: [0.40, 0.60]}, {uniform: [-0.20, 0.20]}]   # base centre on the table
    yaw_deg: {uniform: [0, 360]}
    color: [0.85, 0.25, 0.20, 1.0]

cameras:
  - name: front
    resolution: [640, 480]
    fovy_deg: 58
    position: [1.1, 0.0, 0.65]
    look_at: [0.45, 0.0, 0.0]
    near: 0.1
    far: 3.0
    noise: {depth_sigma: 0.0, dropout: 0.0}

# What the stage machine is asked to do (sim/scenario.h, TaskSpec).
task:
  type: pick          # pick | pick_place | custom (a stage tree in `stages:`)
  target: can         # the object to grasp: a name in objects (one without a count)
  approach: {min: 0.10, max: 0.15}   # pre-grasp stand-off along the approach direction, m
  lift: 0.15          # lift height after grasping, m
  hold: 2.0           # s to hold the target up after lifting
  retries: 2          # re-perceive and re-plan this often after a failed execution
  planning_timeout_s: 10   # wall-clock budget of one plan, s

success:
  min_lift: 0.5      # m
  max_slip: 0.005     # m, target motion relative to the TCP during lift and hold

budgets:
  sim_time_s: 30
  wall_time_s: 120
