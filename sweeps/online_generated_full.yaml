# The online-planning study over generated worlds (test seeds, configs/splits.yaml): 4 families x
# 5 worlds = 20 unseen worlds, all 12 ordered pairs of each generated mission, 4 sensors
# (ground truth, the paper's augmented depth, the nearest-fill ablation, sparse). 960 cells.
#   augplan sweep --sweep sweeps/online_generated_full.yaml --out out/online_generated_full
#   augplan collect out/online_generated_full --layout online
pipeline: ../pipelines/paper/online_planning.yaml
overrides: [vars.worlds=generated]
grid:
  vars.family: [apartment, office, house, hall]
  vars.world: [3000, 3001, 3002, 3003, 3004]
  vars.pair: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
  vars.sensor: [ground_truth, augmented, augmented_nearest, sparse]
trials: 1
