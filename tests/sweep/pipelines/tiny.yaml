# A tiny sweepable pipeline of test stages: `count` values start, start+1, ... plus N(0, sigma)
# noise; `fail` throws at tick `at_tick` (never, by default); metrics: value per tick, and
# success = 1 from the summary.
description: sweep tests — counter, noise, metrics
clock: {dt: 0.5}
seed: 5
stages:
  counter: {type: test.counter, params: {count: 4}}
  noise: {type: test.noise, inputs: {in: counter.value}, params: {sigma: 0.5}}
  fail: {type: test.fail, inputs: {in: noise.out}, params: {at_tick: 1000}}
  m: {type: test.to_metrics, inputs: {in: fail.out}}
