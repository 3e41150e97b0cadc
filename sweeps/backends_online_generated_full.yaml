# The OctoMap backend on the full profile of the online study over generated test worlds (the
# cells of online_generated_full.yaml for ground truth and augmented depth; its TSDF rows are that
# sweep's). 400 cells, about 20 min on 2 cores.
#   augplan sweep --sweep sweeps/backends_online_generated_full.yaml --out out/backends_online_generated_full --jobs 2
#   augplan collect out/backends_online_generated_full --layout online
pipeline: ../pipelines/paper/online_planning.yaml
overrides: [vars.worlds=generated, vars.map=octomap]
grid:
  vars.family: [apartment, office, house, hall]
  vars.world: [3000, 3001, 3002, 3003, 3004]
  vars.pair: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  vars.sensor: [ground_truth, augmented]
trials: 1
