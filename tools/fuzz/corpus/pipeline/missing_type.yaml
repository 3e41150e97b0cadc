# expect-line: 7
# expect-column: 12
# expect-stage: counter
# expect-key: type
# expect-message: missing 'type' (e.g. type: map.tsdf)
stages:
  counter: {params: {count: 3}}
