# Real-data sensor variant "augmented_nearest": the real "sparse" input completed by
# nearest-valid-pixel fill (complete.nearest), the classical baseline of the network.
stages:
  sparse:
    type: sparsify.gradient
    inputs: {rgb: camera.rgb, depth: camera.depth}
    params: {phi: 0.25, z_max: 6.0}
  perception:
    type: complete.nearest
    inputs: {rgb: camera.rgb, depth: sparse.depth}
    params: {report_ms: false}
  map:
    inputs: {depth: perception.depth, info: camera.info, pose: camera.pose}
