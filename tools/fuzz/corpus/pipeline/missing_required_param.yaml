# expect-line: 9
# expect-column: 13
# expect-stage: p
# expect-key: params.name
# expect-message: missing required parameter 'name' (string): a required name
stages:
  p:
    type: test.params
    params: {count: 4}
