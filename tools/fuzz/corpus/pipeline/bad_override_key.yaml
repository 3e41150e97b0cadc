# expect-file: <command line>
# expect-overrides: counter.params.cuont=3
# expect-stage: counter
# expect-key: params.cuont
# expect-message: unknown parameter 'cuont' for test.counter (did you mean 'count'?); 'augplan inspect test.counter' lists its parameters
stages:
  counter: {type: test.counter}
