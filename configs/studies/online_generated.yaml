# World and mission of the online-planning study over generated worlds (docs/worlds.md,
# "Generated worlds"): world vars.world of family vars.family, and a generated mission of 4
# waypoints (clearance >= 0.9 m, every ordered pair connected for the collision radius on the
# ground truth): 12 ordered pairs, vars.pair 0..11. The time budget scales with the pair's
# shortest collision-free path L: max_time = 30 s + 6 s/m * L (90 s at L = 10 m, the budget of the
# four_rooms study, whose pairs are 5-12 m).
# Seeds: configs/splits.yaml (test seeds 3000-3099 for reported numbers).
#   augplan run pipelines/paper/online_planning.yaml vars.worlds=generated vars.family=office vars.world=3000
vars:
  family: apartment
  world: 3000
stages:
  world: {params: {generator: "${family}", seed: "${world}"}}
  mission:
    inputs: {world: world.world}
    params: {generate: 4, pair: "${pair}", waypoint_height: 1.2, waypoint_clearance: 0.9,
             waypoint_radius: "${radius}", waypoint_seed: 1}
  judge: {params: {time_budget: [30.0, 6.0]}}
