# expect-line: 12
# expect-column: 29
# expect-stage: acc
# expect-key: inputs.prev.back
# expect-message: unknown input key 'back' (expected 'from' and 'back_edge')
stages:
  counter: {type: test.counter}
  acc:
    type: test.accumulate
    inputs:
      in: counter.value
      prev: {from: acc.out, back: true}
