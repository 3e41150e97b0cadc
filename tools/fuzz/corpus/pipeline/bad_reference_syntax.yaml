# expect-line: 10
# expect-column: 18
# expect-stage: scale
# expect-key: inputs.in
# expect-message: expected 'stage.port' (append '~' for a back edge), got 'counter'
stages:
  counter: {type: test.counter}
  scale:
    type: test.scale
    inputs: {in: counter}
