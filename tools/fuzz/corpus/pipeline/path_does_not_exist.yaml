# expect-line: 9
# expect-column: 29
# expect-stage: p
# expect-key: params.data
# expect-message: path does not exist: {dir}/no_such_file.bin
stages:
  p:
    type: test.params
    params: {name: x, data: no_such_file.bin}
