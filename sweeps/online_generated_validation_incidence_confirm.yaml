# Session 24: map.tsdf incidence_correction once more, on validation worlds 2027-2036, ground truth
# and augmented (240 trials each, 480 cells), to confirm what the first run
# (sweeps/online_generated_validation_incidence.yaml, worlds 2037-2046) found for ground truth.
# Paired with the rows without it: out/val_s22_gt (ground truth) and out/val_s23_caution2
# (augmented, uncertainty_scales 1). The rule, fixed before the run: docs/results.md, "Session 24".
#   augplan sweep --sweep sweeps/online_generated_validation_incidence_confirm.yaml --out out/val_s24_incidence2 --jobs 2
pipeline: ../pipelines/paper/online_planning.yaml
overrides: [vars.worlds=generated, map.params.incidence_correction=both]
grid:
  vars.sensor: [ground_truth, augmented]
  vars.family: [apartment, office, house, hall]
  vars.world: [2027, 2028, 2029, 2030, 2031, 2032, 2033, 2034, 2035, 2036]
  vars.pair: [0, 2, 4, 6, 8, 10]
trials: 1
