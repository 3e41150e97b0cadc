# expect-line: 9
# expect-column: 31
# expect-stage: p
# expect-key: params.origin
# expect-message: expected a list of 3 elements, got 2
stages:
  p:
    type: test.params
    params: {name: x, origin: [1.0, 2.0]}
