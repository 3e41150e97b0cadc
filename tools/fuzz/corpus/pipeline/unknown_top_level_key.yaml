# expect-line: 5
# expect-column: 1
# expect-key: stage
# expect-message: unknown top-level key 'stage' (did you mean 'stages'?)
stage:
  counter: {type: test.counter}
