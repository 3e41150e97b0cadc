# A flow mapping that is never closed.
# expect-line: 7
# expect-column: 3
# expect-message: malformed YAML: end of map flow not found
stages:
  counter: {type: test.counter, params: {count: 3}
  sink: {type: test.to_metrics}
