# expect-file: inc_bad_param.yaml
# expect-line: 5
# expect-column: 14
# expect-stage: p
# expect-key: params.count
# expect-message: value 1000 is out of range [0, 100]
include: inc_bad_param.yaml
stages:
  p: {params: {name: x}}
