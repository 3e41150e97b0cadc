# expect-line: 7
# expect-column: 46
# expect-stage: replay
# expect-key: params.file
# expect-message: {dir}/inc_bad_param.yaml is not an augplan recording (bad magic; expected "AUGPREC1")
stages:
  replay: {type: core.replay, params: {file: inc_bad_param.yaml}}
