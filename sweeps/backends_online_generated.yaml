# The OctoMap backend on the generated test worlds of the online study (the cells of
# online_generated_quick.yaml for two sensors; its TSDF rows are that sweep's).
#   augplan sweep --sweep sweeps/backends_online_generated.yaml --out out/backends_online_generated --jobs 2
#   augplan collect out/backends_online_generated --layout online
pipeline: ../pipelines/paper/online_planning.yaml
overrides: [vars.worlds=generated, vars.map=octomap]
grid:
  vars.family: [apartment, office, house, hall]
  vars.world: [3000, 3001]
  vars.pair: [0, 5, 10]
  vars.sensor: [ground_truth, augmented]
trials: 1
