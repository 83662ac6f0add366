# The project's grasp-success benchmark: every bundled scenario. `graspsim batch
# suites/regression.yaml` runs it (about 3 minutes at 2 workers on 2 cores) and `graspsim compare
# suites/baselines/regression.json DIR` says whether a change made grasping worse. The quick gate
# is suites/quick.yaml: the first 10 seeds of each entry. Paths are relative to this file.
# Regenerate the baseline with the command in bench/RESULTS.md ("Regression suite, compare and shards");
# a scenario added to scenarios/ is added here and to quick.yaml (a test checks both).

# Upright cylinders seen from the front, the bundled arm: the first three entries, kept as they
# were so that their baseline records carry over.
- {scenario: ../scenarios/pick_cylinder.yaml, seeds: 1-200}
- {scenario: ../scenarios/pick_place_cylinder.yaml, seeds: 1-100}
- {scenario: ../scenarios/clutter.yaml, seeds: 1-200}

# Objects, views and tasks.
- {scenario: ../scenarios/pick_box.yaml, seeds: 1-50}
- {scenario: ../scenarios/pick_bottle.yaml, seeds: 1-50}
- {scenario: ../scenarios/pick_mug.yaml, seeds: 1-50}
- {scenario: ../scenarios/pick_cereal_box.yaml, seeds: 1-50}
- {scenario: ../scenarios/pick_cylinder_top_down.yaml, seeds: 1-50}
- {scenario: ../scenarios/clutter_two_cameras.yaml, seeds: 1-50}
- {scenario: ../scenarios/three_cylinders.yaml, seeds: 1-50}
- {scenario: ../scenarios/three_cylinders_noisy.yaml, seeds: 1-50}
- {scenario: ../scenarios/custom_pick.yaml, seeds: 1-50}

# Robots as users bring them (models/, tools/make_robots.py).
- {scenario: ../scenarios/pick_cylinder_ur5e_yframes.yaml, seeds: 1-30}
- {scenario: ../scenarios/pick_cylinder_ur5e_urdf.yaml, seeds: 1-30}
- {scenario: ../scenarios/pick_cylinder_generic6r.yaml, seeds: 1-30}
- {scenario: ../scenarios/pick_cylinder_generic7r.yaml, seeds: 1-30}
- {scenario: ../scenarios/pick_cylinder_generic7r_urdf.yaml, seeds: 1-30}
