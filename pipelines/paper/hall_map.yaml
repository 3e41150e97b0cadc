# Builds the global-planning map of the industrial_hall study for one sensor variant: the mapping
# flight of configs/flights/industrial_hall_flights.yaml at 4 Hz, 10 cm TSDF + ESDF, saved to
# <output-dir>/<map_dir>/hall_<sensor>.augmap (plus an ESDF slice PNG at the flight height).
#   augplan run pipelines/paper/hall_map.yaml vars.sensor=lidar --output-dir out/maps
# map_dir (relative to the output dir) lets the cells of a sweep put all maps in one folder:
#   augplan sweep --sweep sweeps/global_maps.yaml --out out/global_maps   # -> out/global_maps/maps/
# The lidar map is the study's "ground truth" map (the paper used a VLP-16 scan).
description: industrial_hall mapping flight -> TSDF/ESDF map file, one sensor variant
vars: {sensor: lidar, map: tsdf, voxel: 0.1, max_ray: 20.0, map_dir: "."}
include:
  - ../../configs/flights/industrial_hall_flights.yaml
  - ../../configs/sensors/${sensor}.yaml
  - ../../configs/maps/hall/${map}.yaml   # tsdf (.augmap) | octomap (.bt)
clock: {dt: 0.25}
seed: 5
stages:
  world:
    type: sim.indoor_world
    params: {layout: industrial_hall, seed: 0}
  vehicle:
    type: sim.path_follower
    params: {waypoints: "${hall_flight}", speed: 0.8, yaw: travel, camera_pitch: 5}
  camera:
    type: sim.rgbd_camera
    inputs: {world: world.world, pose: vehicle.camera_pose}
    params: {width: 320, height: 240, hfov_deg: 69.4, max_depth: 40.0}
  quality:
    type: eval.map
    inputs: {map: map.map, world: world.world}
    params: {resolution: "${voxel}", bounds: [0, 0, 0, 30, 20, 3]}
