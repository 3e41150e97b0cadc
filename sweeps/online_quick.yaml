# Quick profile of the online-planning study (Table II top): 14 of the 42 ordered waypoint pairs
# (every start twice, every goal twice: for start i the goals i+1 and i+3 mod 7) x the three
# sensors of the paper's claim. 42 cells; about 10 minutes on 2 cores.
#   augplan sweep --sweep sweeps/online_quick.yaml --out out/online_quick
#   augplan collect out/online_quick
pipeline: ../pipelines/paper/online_planning.yaml
grid:
  vars.sensor: [ground_truth, augmented, sparse]
  vars.pair: [0, 2, 7, 9, 14, 16, 21, 23, 24, 28, 31, 35, 36, 38]
trials: 1
