# Sensor variant "lidar": a 16-beam spinning LiDAR on the vehicle, the paper's ground-truth sensor
# for the real-world study. 0.4 deg azimuth steps keep a revolution at ~14k rays.
stages:
  lidar:
    type: sensor.lidar
    inputs: {world: world.world, pose: vehicle.pose}
    params: {beams: 16, elevation_min: -15, elevation_max: 15, horizontal_resolution: 0.4,
             max_range: 30, range_noise: 0.03, mount: [0, 0, 0.1, 0, 0, 0]}
  map:
    inputs: {cloud: lidar.cloud}
