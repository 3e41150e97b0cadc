# Sensor variant "augmented_nearest": the "sparse" sensor completed by nearest-valid-pixel fill (complete.nearest), the strong classical baseline.
stages:
  noisy:
    type: sensor.kinect_noise
    inputs: {depth: camera.depth}
  sparse:
    type: sparsify.gradient
    inputs: {rgb: camera.rgb, depth: noisy.depth}
    params: {phi: 0.25, z_max: 6.0}
  perception:
    type: complete.nearest
    inputs: {rgb: camera.rgb, depth: sparse.depth}
    params: {report_ms: false}
  map:
    inputs: {depth: perception.depth, info: camera.info, pose: camera.pose}
