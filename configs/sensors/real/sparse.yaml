# Real-data sensor variant "sparse": the gradient sparsifier (phi = 0.25 before the 3x3
# dilation, z <= 6 m) on the recorded Kinect depth. No noise is added: the sensor is real
# (configs/sensors/sparse.yaml adds Kinect noise to a rendered depth; not for real frames).
stages:
  perception:
    type: sparsify.gradient
    inputs: {rgb: camera.rgb, depth: camera.depth}
    params: {phi: 0.25, z_max: 6.0}
  map:
    inputs: {depth: perception.depth, info: camera.info, pose: camera.pose}
