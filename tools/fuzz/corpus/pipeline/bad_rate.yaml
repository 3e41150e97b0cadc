# expect-line: 7
# expect-column: 39
# expect-stage: counter
# expect-key: rate
# expect-message: must be a positive rate in Hz
stages:
  counter: {type: test.counter, rate: 0}
