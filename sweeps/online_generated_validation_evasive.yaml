# Session 26: plan.local_explorer's evasive_stop (a stop whose straight braking comes within the
# radius swerves its rest point sideways; a stop the map has since made unsafe is made again from
# the current state; docs/online-planning.md) on validation worlds 2027-2046 (configs/splits.yaml),
# 4 families x 20 worlds x the even pairs 0-10 = 480 trials, augmented depth (ground truth by the
# override vars.sensor=ground_truth). The rows without it: session 23's
# (sweeps/online_generated_validation_caution.yaml on 2027-2036,
# sweeps/online_generated_validation_caution_fresh.yaml at uncertainty_scales 1 on 2037-2046) and,
# for ground truth, sessions 22-23's. The rule, fixed before the run: docs/results.md, "Session 26".
#   augplan sweep --sweep sweeps/online_generated_validation_evasive.yaml --out out/val_s26/evasive --jobs 2
#   augplan collect out/val_s26/evasive --layout online
pipeline: ../pipelines/paper/online_planning.yaml
overrides: [vars.worlds=generated, vars.sensor=augmented, planner.params.evasive_stop=true]
grid:
  vars.family: [apartment, office, house, hall]
  vars.world: [2027, 2028, 2029, 2030, 2031, 2032, 2033, 2034, 2035, 2036,
               2037, 2038, 2039, 2040, 2041, 2042, 2043, 2044, 2045, 2046]
  vars.pair: [0, 2, 4, 6, 8, 10]
trials: 1
