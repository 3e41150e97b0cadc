# Sensor variant "raw": the consumer active-stereo failure model (sensor.rgbd_raw) applied to the
# rendered depth, with returns out to 20 m (noise grows with z^2; rare erroneous far returns).
stages:
  perception:
    type: sensor.rgbd_raw
    inputs: {depth: camera.depth, material: camera.material, rgb: camera.rgb}
    params: {max_range: 20.0}
  map:
    inputs: {depth: perception.depth, info: camera.info, pose: camera.pose}
