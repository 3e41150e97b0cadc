# Full online-planning study (Table II top): all 42 ordered pairs of the 7 four_rooms waypoints x
# five sensor variants. 210 cells; meant for Slurm (--backend slurm) or a long local run.
#   augplan sweep --sweep sweeps/online_full.yaml --out out/online_full
#   augplan collect out/online_full
pipeline: ../pipelines/paper/online_planning.yaml
grid:
  vars.sensor: [ground_truth, augmented, sparse, raw, augmented_nearest]
  vars.pair: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41]
trials: 1
