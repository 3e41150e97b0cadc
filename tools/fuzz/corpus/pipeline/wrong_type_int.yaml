# expect-line: 9
# expect-column: 30
# expect-stage: p
# expect-key: params.count
# expect-message: expected an integer, got '2.5'
stages:
  p:
    type: test.params
    params: {name: x, count: 2.5}
