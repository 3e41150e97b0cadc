# expect-line: 10
# expect-column: 39
# expect-stage: acc
# expect-key: inputs.prev
# expect-message: cycle without a back edge: acc -> acc; mark one input of the loop as a back edge with a trailing '~' (e.g. 'acc.port~')
stages:
  counter: {type: test.counter}
  acc:
    type: test.accumulate
    inputs: {in: counter.value, prev: acc.out}
