# expect-line: 10
# expect-column: 19
# expect-stage: scale
# expect-key: inputs.inn
# expect-message: unknown input port 'inn' of test.scale (did you mean 'in'?); its inputs are: in
stages:
  counter: {type: test.counter}
  scale:
    type: test.scale
    inputs: {inn: counter.value}
