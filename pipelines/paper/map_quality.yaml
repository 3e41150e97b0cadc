# Map quality (the paper's Table III): fly the four_rooms tour at 4 Hz, integrate the selected
# sensor variant into a 10 cm map (TSDF/ESDF or OctoMap) and, side by side from the same frames, the ideal depth
# into a reference map (the paper's "map obtained from ground truth"). eval.map labels voxels
# with the reference map (free / occupied / unobserved) and compares the two maps' TSDF
# distances: false positives, false negatives, coverage, RMSE.
#   augplan run pipelines/paper/map_quality.yaml vars.sensor=augmented
# The map backend (both maps) by vars.map: tsdf (default) or octomap (configs/maps/map_quality/).
description: Table III — map from one sensor variant vs the map from ground-truth depth
vars: {sensor: sparse, map: tsdf, layout: four_rooms, voxel: 0.1}
include:
  - ../../configs/flights/four_rooms_tour.yaml
  - ../../configs/sensors/${sensor}.yaml
  - ../../configs/maps/map_quality/${map}.yaml   # both maps: tsdf | octomap
clock: {dt: 0.25}
seed: 11
stages:
  world:
    type: sim.indoor_world
    params: {layout: "${layout}", seed: 0}
  vehicle:
    type: sim.path_follower
    params: {waypoints: "${four_rooms_tour}", speed: 0.6, yaw: travel, camera_pitch: 10}
  camera:
    type: sim.rgbd_camera
    inputs: {world: world.world, pose: vehicle.camera_pose}
    params: {width: 320, height: 240, hfov_deg: 69.4, max_depth: 40.0}
  reference_map:
    inputs: {depth: camera.depth, info: camera.info, pose: camera.pose}
  quality:
    type: eval.map
    # No world here: labels and RMSE distances both come from the reference map (TSDF vs TSDF,
    # as the paper); with the world connected the RMSE would be against exact Euclidean
    # distances, which a projective TSDF overestimates at grazing angles (~0.15 m at 10 cm).
    inputs: {map: map.map, reference: reference_map.map}
    params: {resolution: "${voxel}"}
