# Session 23's check of its choice on validation worlds never flown before (2037-2046,
# configs/splits.yaml): plan.local_explorer uncertainty_scales 0 and 1 with the augmented sensor,
# 4 families x 10 worlds x the even pairs 0-10 = 240 trials per row, 480 cells; ground truth (on
# which the option is inert) on the same trials with the -m line below. Run after the choice (made on 2027-2036,
# sweeps/online_generated_validation_caution.yaml), to measure it on fresh worlds; nothing is
# chosen on it. Results: docs/results.md, "Session 23".
#   augplan sweep --sweep sweeps/online_generated_validation_caution_fresh.yaml --out out/val_s23_fresh --jobs 2
#   augplan sweep -m pipelines/paper/online_planning.yaml vars.worlds=generated vars.sensor=ground_truth \
#     vars.family=apartment,office,house,hall vars.world=2037,2038,2039,2040,2041,2042,2043,2044,2045,2046 \
#     vars.pair=0,2,4,6,8,10 --out out/val_s23_fresh_gt --jobs 2
#   augplan collect out/val_s23_fresh --layout online
pipeline: ../pipelines/paper/online_planning.yaml
overrides: [vars.worlds=generated, vars.sensor=augmented]
grid:
  planner.params.uncertainty_scales: [0, 1]
  vars.family: [apartment, office, house, hall]
  vars.world: [2037, 2038, 2039, 2040, 2041, 2042, 2043, 2044, 2045, 2046]
  vars.pair: [0, 2, 4, 6, 8, 10]
trials: 1
