# The global-planning study (Table II bottom) exactly as the paper ran it: 300 trials per cell and
# its 5 s wall-clock RRT* budget, 72 grid points x 300 = 21600 cells, 30 CPU hours; meant for
# Slurm (results then depend on the CPU; global_full.yaml, the iteration budget, does not), e.g.
#   augplan sweep --sweep sweeps/global_maps.yaml --out /scratch/$USER/global_maps --jobs 6
#   augplan sweep --sweep sweeps/global_full_wallclock.yaml --out /scratch/$USER/global_full \
#     vars.map_dir=/scratch/$USER/global_maps/maps --backend slurm --jobs 100 --cells-per-task 30 \
#     --slurm-arg=--time=00:30:00
#   augplan collect /scratch/$USER/global_full
# (a cell takes 5 s of RRT* plus a few ms: each task's cells share one process; map_dir must be on
# a shared file system).
pipeline: ../pipelines/paper/global_planning.yaml
grid:
  vars.pair: [A, B]
  vars.sensor: [lidar, augmented, raw_10m, raw, sparse, augmented_nearest]
  vars.planner: [plan.richter, plan.loco]
  vars.radius: [0.25, 0.4, 0.5]
  vars.rrt_time: 5.0
  vars.rrt_iterations: 0
trials: 300
seed: 1
