# The map backend swapped in the online-planning study (Table II top, four_rooms): TSDF/ESDF vs
# OctoMap/EDT (configs/maps/online/{tsdf,octomap}.yaml) with perfect and with augmented depth,
# on the 14 pairs of the quick profile. 56 cells; the per-tick map cost is in each cell's timing
# table (metrics.json "timing") next to success.
#   augplan sweep --sweep sweeps/backends_online.yaml --out out/backends_online --jobs 2
#   augplan collect out/backends_online --layout online --row-key vars.map,vars.sensor
pipeline: ../pipelines/paper/online_planning.yaml
grid:
  vars.map: [tsdf, octomap]
  vars.sensor: [ground_truth, augmented]
  vars.pair: [0, 2, 7, 9, 14, 16, 21, 23, 24, 28, 31, 35, 36, 38]
trials: 1
