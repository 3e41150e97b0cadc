# Design and tuning set of the online planner on generated worlds: validation seeds only
# (configs/splits.yaml), ground-truth depth, so that what is measured is the planner. 4 families
# x 3 worlds x all 12 ordered pairs = 144 cells. Reported numbers come from the test-seed sweeps.
#   augplan sweep --sweep sweeps/online_generated_validation.yaml --out out/online_generated_validation
#   augplan collect out/online_generated_validation --layout online
pipeline: ../pipelines/paper/online_planning.yaml
overrides: [vars.worlds=generated, vars.sensor=ground_truth]
grid:
  vars.family: [apartment, office, house, hall]
  vars.world: [2000, 2001, 2002]
  vars.pair: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
trials: 1
