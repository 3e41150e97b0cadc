# expect-line: 7
# expect-column: 3
# expect-key: counter
# expect-message: duplicate key (first set at line 6, column 3)
stages:
  counter: {type: test.counter}
  counter: {type: test.counter}
