# expect-line: 9
# expect-column: 31
# expect-stage: p
# expect-key: params.origin
# expect-message: expected a list, got '3'
stages:
  p:
    type: test.params
    params: {name: x, origin: 3}
