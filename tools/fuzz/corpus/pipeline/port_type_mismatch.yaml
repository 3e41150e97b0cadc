# expect-line: 10
# expect-column: 18
# expect-stage: scale
# expect-key: inputs.in
# expect-message: input 'in' expects test.TestNumber but 'goals.goal' carries Goal
stages:
  goals: {type: test.goal_source}
  scale:
    type: test.scale
    inputs: {in: goals.goal}
