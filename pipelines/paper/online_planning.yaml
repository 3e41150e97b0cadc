# Online planning in unknown space (the paper's simulation study, Table II top): the closed loop
#   world -> camera -> sensor variant (sparsify -> complete) -> map (TSDF/ESDF or OctoMap) -> plan.local_explorer -> sim.mav
# at 4 Hz on the embedded four_rooms world, with back edges from the planner into the MAV and from
# the MAV into the mission. Nothing is known at the start. eval.planning judges the flight against the map and the world's
# exact geometry and stops the run on success or after max_time. One run is one trial: ordered
# pair `pair` (0..41) of the 7 waypoints of configs/missions/four_rooms_waypoints.yaml.
#   augplan run pipelines/paper/online_planning.yaml vars.sensor=sparse vars.pair=17
# worlds: four_rooms (the paper's world, configs/studies/online_four_rooms.yaml) or generated
# (any generated world and its generated mission, configs/studies/online_generated.yaml):
#   augplan run pipelines/paper/online_planning.yaml vars.worlds=generated vars.family=house vars.world=3001 vars.pair=5
# sensor: ground_truth, raw, raw_10m, sparse, augmented, augmented_nearest, augmented_ip_basic.
# map: tsdf (TSDF/ESDF, the default) or octomap, each with the same planning spheres:
#   augplan run pipelines/paper/online_planning.yaml vars.map=octomap
# Algorithm and parameters: docs/online-planning.md; sensor variants: configs/sensors/README.md.
description: Table II (top) — one online trial in four_rooms, one sensor variant, one waypoint pair
vars:
  worlds: four_rooms   # four_rooms | generated
  sensor: augmented
  map: tsdf            # map backend: tsdf | octomap (configs/maps/online/)
  pair: 2              # waypoint 0 (room A) -> waypoint 3 (room D)
  voxel: 0.10
  radius: 0.3          # m; the four_rooms doorways are 1 m wide
  max_time: 90.0       # s of simulated flight before the trial counts as failed
include:
  - ../../configs/studies/online_${worlds}.yaml
  - ../../configs/sensors/${sensor}.yaml
  - ../../configs/maps/online/${map}.yaml
clock: {dt: 0.25}
seed: 1
stages:
  world: {type: sim.indoor_world}
  mission:
    type: plan.mission
    inputs: {state: vehicle.state~}
    params: {tolerance: 1.0, mode: sequence}
  vehicle:
    type: sim.mav
    # The planner sets the heading (look along the plan; turn to look around when nothing in
    # view is free to fly to): docs/online-planning.md, "Heading".
    inputs: {trajectory: planner.trajectory~, start: mission.start, heading: planner.heading~}
    params: {yaw: command}
  camera:
    type: sim.rgbd_camera
    inputs: {world: world.world, pose: vehicle.camera_pose}
    params: {width: 320, height: 240, hfov_deg: 69.4, max_depth: 40.0}
  planner:
    type: plan.local_explorer
    inputs: {state: vehicle.state, map: map.map, goal: mission.goal}
    # safety_margin: half a voxel in the hard checks; the map's distances are off by up to about
    # that, and without it 1-9 cm radius violations against the true geometry were the most
    # common failure on the validation worlds (docs/online-planning.md, "The study").
    # uncertainty_scales: loco bends plans away from surfaces the completion network was unsure
    # of (one Laplace scale b); inert for depth without Laplace confidence (ground truth, nearest
    # fill). Chosen in session 23 on validation worlds 2027-2036: augmented 230/240 against 225
    # (collisions 2 against 9; docs/results.md, "Session 23").
    params: {collision_radius: "${radius}", safety_margin: 0.05, uncertainty_scales: 1.0, v_max: 1.0, a_max: 1.0,
             horizon: 2.0, goal_tolerance: 0.3}
  judge:
    type: eval.planning
    inputs: {state: vehicle.state, goal: mission.goal, start: mission.start, map: map.map, world: world.world,
             report: planner.report}
    # A crash is physical: success = goal reached without coming within the radius of the world's
    # geometry. The vehicle's own final map is checked and reported (collision_map,
    # min_clearance_map) but does not fail a trial: with a completion network it holds surfaces
    # predicted after the vehicle passed, where the world is clear (the paper judges in Gazebo).
    params: {collision_radius: "${radius}", tolerance: 1.0, trajectory_file: flight.csv,
             map_collision_fails: false}
