# expect-line: 13
# expect-column: 11
# expect-stage: p
# expect-key: params.waypoints
# expect-message: expected rows of 3 numbers, got 2
stages:
  p:
    type: test.params
    params:
      name: x
      waypoints:
        - [1, 2, 3]
        - [4, 5]
