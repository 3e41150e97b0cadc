stages:
  p:
    type: test.params
    params:
      count: 1000
