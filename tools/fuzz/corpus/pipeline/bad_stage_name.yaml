# expect-line: 6
# expect-column: 3
# expect-stage: my-counter
# expect-message: stage names are letters, digits and '_' (no dots), starting with a letter
stages:
  my-counter: {type: test.counter}
