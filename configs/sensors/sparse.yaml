# Sensor variant "sparse": the weak sensor of the paper — Kinect axial noise on the rendered depth,
# then the gradient sparsifier (phi = 0.25 before the 3x3 dilation, z <= 6 m).
stages:
  noisy:
    type: sensor.kinect_noise
    inputs: {depth: camera.depth}
  perception:
    type: sparsify.gradient
    inputs: {rgb: camera.rgb, depth: noisy.depth}
    params: {phi: 0.25, z_max: 6.0}
  map:
    inputs: {depth: perception.depth, info: camera.info, pose: camera.pose}
