# expect-line: 5
# expect-column: 7
# expect-key: seed
# expect-message: must be a non-negative integer
seed: -3
stages:
  counter: {type: test.counter}
