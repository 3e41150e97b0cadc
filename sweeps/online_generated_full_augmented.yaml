# The augmented row of sweeps/online_generated_full.yaml alone (test seeds, configs/splits.yaml):
# 4 families x 5 worlds x ordered pairs 0-9 = 200 cells, about 14 min on 2 cores. For a change
# that touches only depth with Laplace confidence (e.g. plan.local_explorer uncertainty_scales),
# whose ground-truth and nearest-fill trials stay identical: pair it with those rows of an
# earlier full run. Session 23: out/test_s23/augmented against out/test_s22/full (docs/results.md).
#   augplan sweep --sweep sweeps/online_generated_full_augmented.yaml --out out/online_generated_augmented
#   augplan collect out/online_generated_augmented --layout online
pipeline: ../pipelines/paper/online_planning.yaml
overrides: [vars.worlds=generated]
grid:
  vars.family: [apartment, office, house, hall]
  vars.world: [3000, 3001, 3002, 3003, 3004]
  vars.pair: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  vars.sensor: [augmented]
trials: 1
