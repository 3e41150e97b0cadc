# expect-line: 5
# expect-column: 11
# expect-key: include
# expect-message: include file not found: {dir}/inc_does_not_exist.yaml
include: [inc_does_not_exist.yaml]
stages:
  counter: {type: test.counter}
