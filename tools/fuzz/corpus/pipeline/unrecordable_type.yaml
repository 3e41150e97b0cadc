# expect-line: 8
# expect-column: 5
# expect-stage: rec
# expect-message: core.recorder cannot record messages of type MapHandle (handles to live objects have no file form)
stages:
  maps: {type: test.handle_source}
  rec:
    type: core.recorder
    inputs: {in: maps.map}
