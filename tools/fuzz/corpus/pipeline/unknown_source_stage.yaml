# expect-line: 10
# expect-column: 18
# expect-stage: scale
# expect-key: inputs.in
# expect-message: unknown stage 'cuonter' (did you mean 'counter'?)
stages:
  counter: {type: test.counter}
  scale:
    type: test.scale
    inputs: {in: cuonter.value}
