# The map backend swapped in the online-planning study (Table II top, four_rooms): TSDF/ESDF vs
# OctoMap/EDT (configs/maps/online/{tsdf,octomap}.yaml) with perfect and with augmented depth,
# on all 42 ordered pairs (range(0, 42)). 168 cells, about 8 minutes on 2 cores. The per-tick
# map cost is in each cell's timing.json (stage "map"; insert/EDT/snapshot in "reported_ms").
#   augplan sweep --sweep sweeps/backends_online.yaml --out out/backends_online --jobs 2
#   augplan collect out/backends_online --layout online --row-key vars.map,vars.sensor
pipeline: ../pipelines/paper/online_planning.yaml
grid:
  vars.map: [tsdf, octomap]
  vars.sensor: [ground_truth, augmented]
  vars.pair: range(0, 42)
trials: 1
