# Global planning on a saved map: RRT* from room A of four_rooms to three other rooms on the map
# that pipelines/four_rooms_map.yaml builds, then a smoother (plan.richter, or plan.loco with
# vars.smoother=plan.loco); `eval` judges the RRT* path and `judge` the smoothed trajectory, both
# against that map and the ground-truth world at the collision radius. The paper's global study
# (the industrial hall, every sensor) is pipelines/paper/global_planning.yaml.
#   augplan run pipelines/four_rooms_map.yaml --output-dir out/four_rooms_map   # once
#   augplan run pipelines/global_planning.yaml --output-dir out/global
# max_iterations ends every search before the 5 s time limit on this map, so the metrics file
# is reproducible for a seed; drop it (max_iterations=0) for the paper's pure 5 s budget.
description: four_rooms global planning — map.load -> plan.mission -> plan.rrt_star -> smoother -> eval.planning
vars:
  map_file: ../out/four_rooms_map/four_rooms.apmap
  smoother: plan.richter
  # 0.3 m: the doorways are 1 m wide, so at the paper's 0.4 m only 0.2 m of play remain and the
  # 10 cm map (hallucinated obstacles at unobserved door-frame voxels) closes them (NoPath).
  radius: 0.3
clock: {dt: 0.25}
seed: 1
stages:
  world:
    type: sim.indoor_world
    params: {layout: four_rooms, seed: 0}
  map:
    type: map.load
    params: {file: "${map_file}"}
  mission:
    type: plan.mission
    # One trial per goal, all from the centre of room A (each request draws its own RRT* seed):
    # to the diagonal room D (two doorways), to room B and to room C (one doorway each).
    params:
      start: [-2.5, -2.5, 1.4]
      goals: [[3.0, 2.5, 1.4], [2.5, -2.5, 1.4], [-3.0, 2.0, 1.4]]
  rrt:
    type: plan.rrt_star
    params:
      collision_radius: "${radius}"
      bounds: [-5, -5, 0.3, 5, 5, 2.7]
      time_limit: 5.0
      max_iterations: 20000
    inputs: {goal: mission.goal, start: mission.start, map: map.map}
  eval:
    type: eval.planning
    params: {collision_radius: "${radius}", tolerance: 1.0, trajectory_file: rrt_paths.csv}
    inputs:
      goal: mission.goal
      start: mission.start
      path: rrt.path
      report: rrt.report
      map: map.map
      world: world.world
  smoother:
    type: "${smoother}"
    inputs: {path: rrt.path, map: map.map}
    params: {collision_radius: "${radius}", v_max: 1.0, a_max: 1.0}
  judge:
    type: eval.planning
    params: {collision_radius: "${radius}", tolerance: 1.0, trajectory_file: trajectories.csv}
    inputs: {goal: mission.goal, start: mission.start, trajectory: smoother.trajectory, path: rrt.path,
             map: map.map, world: world.world}
