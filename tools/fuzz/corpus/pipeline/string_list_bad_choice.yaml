# expect-line: 9
# expect-column: 33
# expect-stage: p
# expect-key: params.tags
# expect-message: 'd' is not one of: a, b, c
stages:
  p:
    type: test.params
    params: {name: x, tags: [a, d]}
