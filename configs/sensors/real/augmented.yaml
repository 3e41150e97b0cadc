# Real-data sensor variant "augmented": the real "sparse" input completed by the shipped network.
# Its output carries the Laplace scale b as confidence, which map.tsdf turns into integration
# weights (confidence_mode scale_weight, its default), as configs/sensors/augmented.yaml.
stages:
  sparse:
    type: sparsify.gradient
    inputs: {rgb: camera.rgb, depth: camera.depth}
    params: {phi: 0.25, z_max: 6.0}
  perception:
    type: complete.network
    inputs: {rgb: camera.rgb, depth: sparse.depth}
    params: {model: ../../../models/augplan_completion.onnx, report_ms: false}
  map:
    inputs: {depth: perception.depth, info: camera.info, pose: camera.pose}
