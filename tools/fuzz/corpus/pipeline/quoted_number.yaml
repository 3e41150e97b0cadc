# expect-line: 9
# expect-column: 35
# expect-stage: p
# expect-key: params.voxel_size
# expect-message: expected a number, got the string "0.1"
stages:
  p:
    type: test.params
    params: {name: x, voxel_size: "0.1"}
