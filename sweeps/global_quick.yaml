# Quick profile of the global-planning study (Table II bottom) for a 2-core machine: every
# sensor x planner x radius x pair with a few trials and an RRT* iteration budget instead of the
# paper's 5 s wall-clock budget (reproducible, independent of the CPU). Needs the maps first:
#   augplan sweep --sweep sweeps/global_maps.yaml --out out/global_maps --jobs 2
#   augplan sweep --sweep sweeps/global_quick.yaml --out out/global_quick --jobs 2
#   augplan collect out/global_quick
# The maps are read from the pipeline's default map_dir, <repo>/out/global_maps/maps; maps
# elsewhere: add vars.map_dir=/abs/path/maps after the sweep file.
pipeline: ../pipelines/paper/global_planning.yaml
grid:
  vars.pair: [A, B]
  vars.sensor: [lidar, augmented, raw_10m, raw, sparse, augmented_nearest]
  vars.planner: [plan.richter, plan.loco]
  vars.radius: [0.25, 0.4, 0.5]
  vars.rrt_iterations: 3000
  vars.rrt_time: 60.0
trials: 2
seed: 1
