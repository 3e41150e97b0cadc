# Quick profile of the online-planning study over generated worlds (test seeds, configs/splits.yaml):
# 4 families x 2 worlds = 8 unseen worlds, 3 of the 12 ordered pairs of each generated mission
# (pairs 0, 5, 10: every waypoint starts or ends at least one), 3 sensors. 72 cells.
#   augplan sweep --sweep sweeps/online_generated_quick.yaml --out out/online_generated_quick
#   augplan collect out/online_generated_quick --layout online
pipeline: ../pipelines/paper/online_planning.yaml
overrides: [vars.worlds=generated]
grid:
  vars.family: [apartment, office, house, hall]
  vars.world: [3000, 3001]
  vars.pair: [0, 5, 10]
  vars.sensor: [ground_truth, augmented, sparse]
trials: 1
