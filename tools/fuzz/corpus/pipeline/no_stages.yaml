# expect-line: 5
# expect-column: 1
# expect-key: stages
# expect-message: a pipeline needs a 'stages:' mapping with at least one stage
seed: 3
