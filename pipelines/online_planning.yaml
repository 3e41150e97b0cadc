# The README's main job: one online-planning trial of the paper's simulation study on the embedded
# four_rooms world with the paper's system — gradient-sparsified RGB-D completed by the shipped
# network, TSDF/ESDF map, local explorer, perfect-tracking MAV, 4 Hz — from waypoint 0 (room A) to
# waypoint 3 (room D). The whole study (7 sensors x 42 pairs) is pipelines/paper/online_planning.yaml
# under `augplan sweep` (docs/results.md). Outputs: metrics.json (eval.planning's verdict), flight.csv.
description: four_rooms online planning, augmented depth, waypoint 0 -> 3
include: paper/online_planning.yaml
vars: {sensor: augmented, pair: 2}
