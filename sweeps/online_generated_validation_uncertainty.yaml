# Choosing map.tsdf esdf_uncertainty_scales for the augmented sensor (session 22) on validation
# worlds never flown before (2027-2036; configs/splits.yaml): augmented depth, 4 families x 10 worlds
# x the even pairs 0-10 x k in {0, 1} = 480 cells. k = 1 was fixed before the run (one Laplace
# scale: P(surface nearer than the offset source) = exp(-1)/2 = 18 %); the run decides only
# whether it is used. Results: docs/results.md, "Session 22".
#   augplan sweep --sweep sweeps/online_generated_validation_uncertainty.yaml --out out/val_s22 --jobs 2
#   augplan collect out/val_s22 --layout online
pipeline: ../pipelines/paper/online_planning.yaml
overrides: [vars.worlds=generated, vars.sensor=augmented]
grid:
  map.params.esdf_uncertainty_scales: [0, 1]
  vars.family: [apartment, office, house, hall]
  vars.world: [2027, 2028, 2029, 2030, 2031, 2032, 2033, 2034, 2035, 2036]
  vars.pair: [0, 2, 4, 6, 8, 10]
trials: 1
