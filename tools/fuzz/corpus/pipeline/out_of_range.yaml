# expect-line: 11
# expect-column: 19
# expect-stage: p
# expect-key: params.voxel_size
# expect-message: value 5 is out of range [0.01, 1] m
stages:
  p:
    type: test.params
    params:
      name: x
      voxel_size: 5.0
