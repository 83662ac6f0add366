# The quick regression gate: the first 10 seeds of every entry of suites/regression.yaml (a test
# checks that the two list the same scenarios), compared seed for seed with the full suite's
# baseline. Episodes are deterministic, so any changed outcome fails it:
#   graspsim batch suites/quick.yaml --out out/quick
#   graspsim compare suites/baselines/regression.json out/quick --exact
# About 30 s at 2 workers on 2 cores. Paths are relative to this file.
- {scenario: ../scenarios/pick_cylinder.yaml, seeds: 1-10}
- {scenario: ../scenarios/pick_place_cylinder.yaml, seeds: 1-10}
- {scenario: ../scenarios/clutter.yaml, seeds: 1-10}
- {scenario: ../scenarios/pick_box.yaml, seeds: 1-10}
- {scenario: ../scenarios/pick_bottle.yaml, seeds: 1-10}
- {scenario: ../scenarios/pick_mug.yaml, seeds: 1-10}
- {scenario: ../scenarios/pick_cereal_box.yaml, seeds: 1-10}
- {scenario: ../scenarios/pick_cylinder_top_down.yaml, seeds: 1-10}
- {scenario: ../scenarios/clutter_two_cameras.yaml, seeds: 1-10}
- {scenario: ../scenarios/three_cylinders.yaml, seeds: 1-10}
- {scenario: ../scenarios/three_cylinders_noisy.yaml, seeds: 1-10}
- {scenario: ../scenarios/custom_pick.yaml, seeds: 1-10}
- {scenario: ../scenarios/pick_cylinder_ur5e_yframes.yaml, seeds: 1-10}
- {scenario: ../scenarios/pick_cylinder_ur5e_urdf.yaml, seeds: 1-10}
- {scenario: ../scenarios/pick_cylinder_generic6r.yaml, seeds: 1-10}
- {scenario: ../scenarios/pick_cylinder_generic7r.yaml, seeds: 1-10}
- {scenario: ../scenarios/pick_cylinder_generic7r_urdf.yaml, seeds: 1-10}
