# Sensor variant "raw_10m": the raw sensor with a hard cut at 10 m (the paper's "raw (< 10 m)").
stages:
  raw:
    type: sensor.rgbd_raw
    inputs: {depth: camera.depth, material: camera.material, rgb: camera.rgb}
    params: {max_range: 20.0}
  perception:
    type: sparsify.range
    inputs: {depth: raw.depth}
    params: {z_max: 10.0}
  map:
    inputs: {depth: perception.depth, info: camera.info, pose: camera.pose}
