# Full profile of the global-planning study (Table II bottom) on this machine: the paper's 300
# trials per entry, 72 grid points x 300 = 21600 cells, with an RRT* iteration budget (3000, as
# the quick profile) instead of the paper's 5 s wall-clock budget, so that the results do not
# depend on the CPU (the wall-clock variant: global_full_wallclock.yaml). The cells of a grid
# point share one worker process per batch (worlds and maps loaded once): about 30 minutes on
# 2 cores.
#   augplan sweep --sweep sweeps/global_maps.yaml --out out/global_maps --jobs 2
#   augplan sweep --sweep sweeps/global_full.yaml --out out/global_full --jobs 2 vars.map_dir=$PWD/out/global_maps/maps
#   augplan collect out/global_full --layout global --stage judge
pipeline: ../pipelines/paper/global_planning.yaml
grid:
  vars.pair: [A, B]
  vars.sensor: [lidar, augmented, raw_10m, raw, sparse, augmented_nearest]
  vars.planner: [plan.richter, plan.loco]
  vars.radius: [0.25, 0.4, 0.5]
  vars.rrt_iterations: 3000
  vars.rrt_time: 60.0
trials: 300
seed: 1
