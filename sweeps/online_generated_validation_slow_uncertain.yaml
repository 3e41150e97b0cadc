# Session 24: plan.local_explorer uncertain_v_max 0.5 m/s (an uncertain plan - one that passes
# only in the map's own distances, not in the cautious view - is flown at half the top speed),
# augmented, validation worlds 2037-2046 (configs/splits.yaml), 4 families x 10 worlds x the even
# pairs 0-10 = 240 cells. Paired with the uncertainty_scales 1 row of
# sweeps/online_generated_validation_caution_fresh.yaml (the same trials without it). The rule,
# fixed before the run: docs/results.md, "Session 24".
#   augplan sweep --sweep sweeps/online_generated_validation_slow_uncertain.yaml --out out/val_s24_slow --jobs 2
pipeline: ../pipelines/paper/online_planning.yaml
overrides: [vars.worlds=generated, vars.sensor=augmented, planner.params.uncertain_v_max=0.5]
grid:
  vars.family: [apartment, office, house, hall]
  vars.world: [2037, 2038, 2039, 2040, 2041, 2042, 2043, 2044, 2045, 2046]
  vars.pair: [0, 2, 4, 6, 8, 10]
trials: 1
