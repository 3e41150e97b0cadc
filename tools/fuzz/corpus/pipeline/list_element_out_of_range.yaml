# expect-line: 9
# expect-column: 34
# expect-stage: p
# expect-key: params.sizes
# expect-message: value 50 is out of range [1, 10]
stages:
  p:
    type: test.params
    params: {name: x, sizes: [1, 50]}
