# Session 24: map.tsdf confidence_free_space false (carving updates in front of a predicted
# surface weighted by the same precision factor 1/(1+(b/b0)^2) as the surface, not by at least
# 1/2), augmented, validation worlds 2037-2046 (configs/splits.yaml), 4 families x 10 worlds x the
# even pairs 0-10 = 240 cells. Paired with the uncertainty_scales 1 row of
# sweeps/online_generated_validation_caution_fresh.yaml. The rule, fixed before the run:
# docs/results.md, "Session 24".
#   augplan sweep --sweep sweeps/online_generated_validation_free_space.yaml --out out/val_s24_free --jobs 2
pipeline: ../pipelines/paper/online_planning.yaml
overrides: [vars.worlds=generated, vars.sensor=augmented, map.params.confidence_free_space=false]
grid:
  vars.family: [apartment, office, house, hall]
  vars.world: [2037, 2038, 2039, 2040, 2041, 2042, 2043, 2044, 2045, 2046]
  vars.pair: [0, 2, 4, 6, 8, 10]
trials: 1
