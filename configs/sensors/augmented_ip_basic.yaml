# Sensor variant "augmented_ip_basic": the "sparse" sensor completed by IP-Basic (complete.ip_basic, retuned for indoor depth).
stages:
  noisy:
    type: sensor.kinect_noise
    inputs: {depth: camera.depth}
  sparse:
    type: sparsify.gradient
    inputs: {rgb: camera.rgb, depth: noisy.depth}
    params: {phi: 0.25, z_max: 6.0}
  perception:
    type: complete.ip_basic
    inputs: {rgb: camera.rgb, depth: sparse.depth}
    params: {report_ms: false}
  map:
    inputs: {depth: perception.depth, info: camera.info, pose: camera.pose}
