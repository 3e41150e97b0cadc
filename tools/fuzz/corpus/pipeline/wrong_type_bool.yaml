# expect-line: 9
# expect-column: 32
# expect-stage: p
# expect-key: params.enabled
# expect-message: expected true or false, got 'maybe'
stages:
  p:
    type: test.params
    params: {name: x, enabled: maybe}
