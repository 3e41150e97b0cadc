# Builds the global map that pipelines/global_planning.yaml plans on: the four_rooms
# tour (all four rooms, through the four doorways) with an ideal RGB-D camera at 4 Hz, integrated
# into a 10 cm TSDF + ESDF with the paper's planning-map rules (unknown within 3 m of the camera
# becomes an obstacle), saved at the end.
#   augplan run pipelines/four_rooms_map.yaml --output-dir out/four_rooms_map
# writes out/four_rooms_map/four_rooms.apmap (and an ESDF slice at 1.4 m for a look).
description: four_rooms tour, ideal RGB-D -> TSDF/ESDF map saved for global planning
include: ../configs/flights/four_rooms_tour.yaml
clock: {dt: 0.25}
seed: 7
stages:
  world:
    type: sim.indoor_world
    params: {layout: four_rooms, seed: 0}
  flight:
    type: sim.path_follower
    params: {waypoints: "${four_rooms_tour}", speed: 0.6, yaw: travel, camera_pitch: 10}
  camera:
    type: sim.rgbd_camera
    inputs: {world: world.world, pose: flight.camera_pose}
    params: {width: 320, height: 240, hfov_deg: 69.4, max_depth: 10}
  map:
    type: map.tsdf
    inputs: {depth: camera.depth, info: camera.info, pose: camera.pose}
    params:
      voxel_size: 0.10
      max_ray_length: 5.0
      update_esdf_every: 4
      save: four_rooms.apmap
      slice_png: four_rooms_slice.png
      slice_height: 1.4
