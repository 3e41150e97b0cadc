# expect-line: 10
# expect-column: 13
# expect-stage: add
# expect-key: inputs.b
# expect-message: required input 'b' (test.TestNumber) is not connected: second
stages:
  counter: {type: test.counter}
  add:
    type: test.add
    inputs: {a: counter.value}
