# Session 22's choice for the augmented sensor, on validation worlds never flown before
# (2027-2036; configs/splits.yaml): complete.network measured_min_scale x map.tsdf
# esdf_uncertainty_scales k, augmented depth, 4 families x 10 worlds x the even pairs 0-10 = 960
# cells (run as two sweeps of 480, one per measured_min_scale value: out/val_s22 with false and
# out/val_s22_measured with true). k = 1 was fixed before the runs (one Laplace scale:
# P(surface nearer than the offset source) = exp(-1)/2 = 18 %). Results: docs/results.md,
# "Session 22" (measured_min_scale true, k 0: 225/240, chosen; false, 0: 220; false, 1: 214;
# true, 1: 219).
#   augplan sweep --sweep sweeps/online_generated_validation_uncertainty.yaml --out out/val_s22 --jobs 2
#   augplan collect out/val_s22 --layout online
pipeline: ../pipelines/paper/online_planning.yaml
overrides: [vars.worlds=generated, vars.sensor=augmented]
grid:
  perception.params.measured_min_scale: [false, true]
  map.params.esdf_uncertainty_scales: [0, 1]
  vars.family: [apartment, office, house, hall]
  vars.world: [2027, 2028, 2029, 2030, 2031, 2032, 2033, 2034, 2035, 2036]
  vars.pair: [0, 2, 4, 6, 8, 10]
trials: 1
