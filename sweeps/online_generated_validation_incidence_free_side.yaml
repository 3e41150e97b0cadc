# Session 24: map.tsdf incidence_correction free_side (in-band distances scaled to the tangent
# plane only in front of surfaces; docs/maps.md) on validation worlds 2037-2046
# (configs/splits.yaml), ground truth and augmented, 4 families x 10 worlds x the even pairs 0-10
# = 240 trials per sensor, 480 cells. Paired with the rows of the same trials without it
# (sweeps/online_generated_validation_caution_fresh.yaml) and with `both`
# (sweeps/online_generated_validation_incidence.yaml). The rule, fixed before the run:
# docs/results.md, "Session 24".
#   augplan sweep --sweep sweeps/online_generated_validation_incidence_free_side.yaml --out out/val_s24_free_side --jobs 2
pipeline: ../pipelines/paper/online_planning.yaml
overrides: [vars.worlds=generated, map.params.incidence_correction=free_side]
grid:
  vars.sensor: [ground_truth, augmented]
  vars.family: [apartment, office, house, hall]
  vars.world: [2037, 2038, 2039, 2040, 2041, 2042, 2043, 2044, 2045, 2046]
  vars.pair: [0, 2, 4, 6, 8, 10]
trials: 1
