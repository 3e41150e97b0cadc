# Session 23's choice for the planner, on validation worlds 2027-2036 (configs/splits.yaml):
# plan.local_explorer uncertainty_scales k (plan first as if surfaces with a Laplace scale b were
# k b nearer, fly in the map's own distances where that blocks every plan), with the augmented
# sensor (measured_min_scale, session 22), 4 families x 10 worlds x the even pairs 0-10 = 240
# cells per value. k = 0 is session 22's row (225/240, out/val_s22_measured); k = 1 was fixed
# before the run, as for map.tsdf's esdf_uncertainty_scales. Results: docs/results.md, "Session 23".
#   augplan sweep --sweep sweeps/online_generated_validation_caution.yaml --out out/val_s23_caution --jobs 2
#   augplan collect out/val_s23_caution --layout online
pipeline: ../pipelines/paper/online_planning.yaml
overrides: [vars.worlds=generated, vars.sensor=augmented]
grid:
  planner.params.uncertainty_scales: [1]
  vars.family: [apartment, office, house, hall]
  vars.world: [2027, 2028, 2029, 2030, 2031, 2032, 2033, 2034, 2035, 2036]
  vars.pair: [0, 2, 4, 6, 8, 10]
trials: 1
