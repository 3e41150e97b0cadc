# expect-line: 7
# expect-column: 19
# expect-stage: counter
# expect-key: type
# expect-message: unknown stage type 'test.countr' (did you mean 'test.counter'?); 'augplan plugins' lists the known types
stages:
  counter: {type: test.countr}
