# expect-line: 9
# expect-column: 35
# expect-stage: p
# expect-key: params.origin
# expect-message: expected a finite number, got inf
stages:
  p:
    type: test.params
    params: {name: x, origin: [0, .inf, 0]}
