# The online-planning study over generated worlds (test seeds, configs/splits.yaml): 4 families x
# 5 worlds = 20 unseen worlds, ordered pairs 0-9 of each generated mission, 3 sensors (ground
# truth, the paper's augmented depth, the nearest-fill ablation). 600 cells, about 45 min on 2
# cores. Sparse depth (which times out in nearly every trial, so each of its cells runs the whole
# budget) is compared on the same trials in sweeps/online_generated_quick.yaml.
#   augplan sweep --sweep sweeps/online_generated_full.yaml --out out/online_generated_full
#   augplan collect out/online_generated_full --layout online
pipeline: ../pipelines/paper/online_planning.yaml
overrides: [vars.worlds=generated]
grid:
  vars.family: [apartment, office, house, hall]
  vars.world: [3000, 3001, 3002, 3003, 3004]
  vars.pair: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  vars.sensor: [ground_truth, augmented, augmented_nearest]
trials: 1
