# expect-file: inc_cycle_b.yaml
# expect-line: 1
# expect-column: 10
# expect-key: include
# expect-message: include cycle: include_cycle.yaml -> inc_cycle_a.yaml -> inc_cycle_b.yaml -> inc_cycle_a.yaml
include: inc_cycle_a.yaml
stages:
  counter: {type: test.counter}
