# expect-line: 11
# expect-column: 7
# expect-stage: p
# expect-key: params.voxle_size
# expect-message: unknown parameter 'voxle_size' for test.params (did you mean 'voxel_size'?); 'augplan inspect test.params' lists its parameters
stages:
  p:
    type: test.params
    params:
      name: x
      voxle_size: 0.05
