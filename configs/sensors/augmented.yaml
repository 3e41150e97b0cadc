# Sensor variant "augmented": the "sparse" sensor completed by the shipped completion network (depth + Laplace scale, which map.tsdf turns into weights).
stages:
  noisy:
    type: sensor.kinect_noise
    inputs: {depth: camera.depth}
  sparse:
    type: sparsify.gradient
    inputs: {rgb: camera.rgb, depth: noisy.depth}
    params: {phi: 0.25, z_max: 6.0}
  perception:
    type: complete.network
    inputs: {rgb: camera.rgb, depth: sparse.depth}
    params: {model: ../../models/augplan_completion.onnx, report_ms: false}
  map:
    inputs: {depth: perception.depth, info: camera.info, pose: camera.pose}
