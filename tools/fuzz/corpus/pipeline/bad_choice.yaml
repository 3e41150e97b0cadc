# expect-line: 9
# expect-column: 29
# expect-stage: p
# expect-key: params.mode
# expect-message: 'fsat' is not one of: fast, merged, simple (did you mean 'fast'?)
stages:
  p:
    type: test.params
    params: {name: x, mode: fsat}
