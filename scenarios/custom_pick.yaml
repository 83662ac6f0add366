# A pick spelled out as a custom stage tree (task.type custom): the same scene as
# scenarios/pick_cylinder.yaml, and the stages that type pick stands for, so that a variation
# (another planner, a different approach, extra scene changes) is a matter of editing the tree.
# The schema of every stage type is documented at StageSpec in sim/scenario.h.
name: custom_pick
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
  - name: can
    shape: cylinder
    radius: {uniform: [0.025, 0.040]}
    height: {uniform: [0.08, 0.15]}
    mass: {uniform: [0.2, 0.4]}
    friction: {uniform: [0.8, 1.2]}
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
  type: custom        # the stage tree below, run as the children of one serial container
  target: can         # the object `target` means in the stages: a name in objects
  retries: 2          # re-perceive and re-plan this often after a failed execution
  planning_timeout_s: 10   # wall-clock budget of one plan, s
  stages:
    - type: current_state     # the robot as it is now: the start of every solution
      name: current
    - type: gripper
      name: open gripper
      width: open             # open | close | a width in [0, 0.085] m
    - type: connect           # free-space motion from the start to the grasp side below
      name: move to grasp
      planner: RRTConnect     # RRTConnect | RRTstar | PRM | BiTRRT | KPIECE1
      time_budget_s: 5        # s per planning call
    - type: serial
      name: grasp
      children:
        # A move_relative placed before the generator propagates backward from the grasp: the
        # pre-grasp is found by moving from the grasp pose against `direction`, and the approach
        # is then executed forward along it (the TCP's z axis points into the grasp).
        - type: move_relative
          name: approach
          direction: [0, 0, 1]
          frame: tcp          # world | tcp: the frame `direction` is given in
          min_distance: 0.10  # m
          max_distance: 0.15  # m: the motion may stop anywhere in [min, max]
        - type: compute_ik    # joint solutions for the poses of its one generator child
          name: grasp pose IK
          max_ik_solutions: 8
          children:
            - type: generate_grasps   # scored grasp candidates from the perceived target
              name: grasp candidates
              max_candidates: 16
              min_score: 0.2          # in [0, 1]
        - type: modify_planning_scene
          name: allow finger contact
          allow: [fingers, target]    # the fingers may touch the target from here on
        - type: gripper
          name: close gripper
          width: close
        - type: modify_planning_scene
          name: attach target
          attach: target              # the target moves with the gripper from here on
        - type: modify_planning_scene
          name: allow lifting off the table
          allow: [target, table]      # the padded target reaches into the table it stands on
        - type: move_relative
          name: lift
          direction: [0, 0, 1]
          frame: world
          min_distance: 0.10  # m
          max_distance: 0.15  # m

success:
  min_lift: 0.10      # m
  max_slip: 0.005     # m, target motion relative to the TCP during lift and hold

budgets:
  sim_time_s: 30
  wall_time_s: 120
