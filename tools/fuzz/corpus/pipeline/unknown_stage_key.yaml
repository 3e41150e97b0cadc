# expect-line: 9
# expect-column: 5
# expect-stage: counter
# expect-key: param
# expect-message: unknown stage key 'param' (did you mean 'params'?)
stages:
  counter:
    type: test.counter
    param: {count: 3}
