# Full profile of the global-planning study (Table II bottom): the paper's 300 trials per cell and
# its 5 s wall-clock RRT* budget, 72 grid points x 300 = 21600 cells; meant for Slurm, e.g.
#   augplan sweep --sweep sweeps/global_maps.yaml --out /scratch/$USER/global_maps --jobs 6
#   augplan sweep --sweep sweeps/global_full.yaml --out /scratch/$USER/global_full \
#     vars.map_dir=/scratch/$USER/global_maps/maps --backend slurm --jobs 100 --cells-per-task 30 \
#     --slurm-arg=--time=00:30:00
#   augplan collect /scratch/$USER/global_full
# (a cell takes about 6-7 s: 5 s RRT* + loading two maps; map_dir must be on a shared file system).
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
