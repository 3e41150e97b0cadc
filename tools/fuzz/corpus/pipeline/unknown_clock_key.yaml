# expect-line: 5
# expect-column: 19
# expect-key: clock.rate
# expect-message: unknown clock key 'rate'
clock: {dt: 0.25, rate: 4}
stages:
  counter: {type: test.counter}
