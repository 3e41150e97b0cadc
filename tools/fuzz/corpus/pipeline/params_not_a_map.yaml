# expect-line: 9
# expect-column: 13
# expect-stage: p
# expect-key: params
# expect-message: expected a mapping of parameters, got a list
stages:
  p:
    type: test.params
    params: [name, x]
