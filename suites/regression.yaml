# The project's grasp-success benchmark: `graspsim batch suites/regression.yaml` runs it and
# `graspsim compare suites/baselines/regression.json DIR` says whether a change made grasping
# worse. Paths are relative to this file. Regenerate the baseline with the command in
# bench/RESULTS.md ("Regression suite and baseline").
- {scenario: ../scenarios/pick_cylinder.yaml, seeds: 1-200}
- {scenario: ../scenarios/pick_place_cylinder.yaml, seeds: 1-100}
- {scenario: ../scenarios/clutter.yaml, seeds: 1-200}
