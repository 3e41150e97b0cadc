# A source that never ends: runs until clock.max_ticks (about 1 us per tick), for the resume and
# timeout tests. counter.params.count=4 makes it end at once.
description: sweep tests — a run whose length is set by clock.max_ticks
clock: {dt: 0.001, max_ticks: 1000000000000}
seed: 1
stages:
  counter: {type: test.counter, params: {count: 0}}
  scale: {type: test.scale, inputs: {in: counter.value}, params: {factor: 2}}
