# Session 26: complete.network's flip_average (the model run on the frame and on its mirror image,
# the two outputs averaged; docs/depth-completion.md) against the shipped setting, on validation
# worlds 2027-2046 (configs/splits.yaml), augmented depth, 4 families x 20 worlds x the even pairs
# 0-10 = 480 trials. The shipped setting's rows of the same trials are session 23's
# (sweeps/online_generated_validation_caution.yaml on 2027-2036,
# sweeps/online_generated_validation_caution_fresh.yaml at uncertainty_scales 1 on 2037-2046). The
# rule, fixed before the run: docs/results.md, "Session 26".
#   augplan sweep --sweep sweeps/online_generated_validation_flip.yaml --out out/val_s26/flip --jobs 2
#   augplan collect out/val_s26/flip --layout online
pipeline: ../pipelines/paper/online_planning.yaml
overrides: [vars.worlds=generated, vars.sensor=augmented, perception.params.flip_average=true]
grid:
  vars.family: [apartment, office, house, hall]
  vars.world: [2027, 2028, 2029, 2030, 2031, 2032, 2033, 2034, 2035, 2036,
               2037, 2038, 2039, 2040, 2041, 2042, 2043, 2044, 2045, 2046]
  vars.pair: [0, 2, 4, 6, 8, 10]
trials: 1
