# expect-line: 5
# expect-column: 13
# expect-key: clock.dt
# expect-message: must be a positive number of seconds
clock: {dt: -0.25}
stages:
  counter: {type: test.counter}
