# expect-line: 8
# expect-column: 35
# expect-message: undefined variable '${voxel_siz}' (did you mean 'voxel_size'?); define it under 'vars:' or with +vars.voxel_siz=...
vars: {voxel_size: 0.1}
stages:
  p:
    type: test.params
    params: {name: x, voxel_size: "${voxel_siz}"}
