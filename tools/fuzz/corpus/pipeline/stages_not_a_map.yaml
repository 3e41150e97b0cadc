# expect-line: 5
# expect-column: 9
# expect-key: stages
# expect-message: expected a mapping of stage names to stages, got a list
stages: [counter, sink]
