# expect-line: 6
# expect-column: 1
# expect-message: more than one YAML document ('---') in one file
stages:
  counter: {type: test.counter}
---
stages:
  other: {type: test.counter}
