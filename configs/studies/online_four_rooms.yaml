# World and mission of the online-planning study: the paper's four_rooms world with its 7
# hand-picked waypoints (42 ordered pairs, vars.pair 0..41) and a fixed time budget (vars.max_time).
# Selected by vars.worlds=four_rooms in pipelines/paper/online_planning.yaml (the default).
include: ../missions/four_rooms_waypoints.yaml
stages:
  world: {params: {layout: four_rooms, seed: 0}}
  mission: {params: {waypoints: "${four_rooms_waypoints}", pair: "${pair}"}}
  judge: {params: {max_time: "${max_time}"}}
