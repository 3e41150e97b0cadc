# expect-line: 6
# expect-column: 12
# expect-stage: counter
# expect-message: expected a mapping {type, params, inputs}, got a scalar
stages:
  counter: test.counter
