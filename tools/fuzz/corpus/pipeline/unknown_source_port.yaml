# expect-line: 10
# expect-column: 18
# expect-stage: scale
# expect-key: inputs.in
# expect-message: stage 'counter' (test.counter) has no output 'valeu' (did you mean 'value'?); its outputs are: value
stages:
  counter: {type: test.counter}
  scale:
    type: test.scale
    inputs: {in: counter.valeu}
