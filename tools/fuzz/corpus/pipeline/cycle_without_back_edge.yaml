# expect-line: 10
# expect-column: 35
# expect-stage: add
# expect-key: inputs.b
# expect-message: cycle without a back edge: add -> scale -> add; mark one input of the loop as a back edge with a trailing '~' (e.g. 'scale.port~')
stages:
  counter: {type: test.counter}
  add:
    type: test.add
    inputs: {a: counter.value, b: scale.out}
  scale:
    type: test.scale
    inputs: {in: add.sum}
