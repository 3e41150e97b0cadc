# Global planning in the industrial_hall (the paper's real-world study, Table II bottom, in
# simulation): load the map one sensor variant built on the mapping flight (hall_map.yaml), plan
# RRT* between the start and goal of pair A or B on it, smooth with Richter's polynomials or loco
# (both checked against the same map), and judge the trajectory twice:
#   judge        against the lidar map (the paper's ground truth): success = planned on the
#                sensor's map and free in the lidar map at the radius (unknown = collision);
#                collision_map = the paper's C (failure due to collision with ground truth);
#   judge_world  against the world's exact geometry at the radius (a check the paper could not do;
#                the 10 cm maps put surfaces up to about a voxel off, so it is stricter).
#   augplan sweep --sweep sweeps/global_maps.yaml --out out/global_maps   # the maps, once
#   augplan run pipelines/paper/global_planning.yaml vars.sensor=augmented vars.pair=B \
#     vars.planner=plan.loco vars.radius=0.4 vars.map_dir=$PWD/out/global_maps/maps
# vars.map=octomap loads the .bt maps of `hall_map.yaml vars.map=octomap` instead.
# One run is one trial; the seed (--seed / sweep trials) draws RRT*'s random tree. rrt_time is the
# wall-clock budget (the paper: 5 s); rrt_iterations > 0 with a generous rrt_time makes the
# iteration count bind instead, so results do not depend on the CPU (the quick profile).
description: Table II (bottom) — RRT* + Richter or loco on a saved hall map, judged against the lidar map and the world
vars: {sensor: lidar, gt_sensor: lidar, map: tsdf, pair: A, planner: plan.richter, radius: 0.4,
       map_dir: "${pipeline_dir}/../../out/global_maps/maps", rrt_time: 5.0, rrt_iterations: 0}
include:
  - ../../configs/missions/hall_pair_${pair}.yaml
  - ../../configs/maps/global/${map}.yaml   # map + gt_map: tsdf (.augmap) | octomap (.bt)
seed: 1
stages:
  world:
    type: sim.indoor_world
    params: {layout: industrial_hall, seed: 0}
  mission:
    type: plan.mission
    params: {start: "${start}", goal: "${goal}", tolerance: 1.0}
  rrt:
    type: plan.rrt_star
    inputs: {goal: mission.goal, start: mission.start, map: map.map}
    params: {collision_radius: "${radius}", time_limit: "${rrt_time}", max_iterations: "${rrt_iterations}"}
  smoother:
    type: "${planner}"
    inputs: {path: rrt.path, map: map.map}
    params: {collision_radius: "${radius}", v_max: 1.0, a_max: 1.0}
  judge:
    type: eval.planning
    inputs: {trajectory: smoother.trajectory, path: rrt.path, goal: mission.goal, map: gt_map.map}
    params: {collision_radius: "${radius}", trajectory_file: trajectory.csv}
  judge_world:
    type: eval.planning
    inputs: {trajectory: smoother.trajectory, path: rrt.path, goal: mission.goal, map: map.map, world: world.world}
    params: {collision_radius: "${radius}"}
