# expect-file: <command line>
# expect-overrides: clock.speed=3
# expect-key: clock.speed
# expect-message: override 'clock.speed=3': no key 'clock.speed' in the config; to add it use '+clock.speed=3'
clock: {dt: 0.5}
stages:
  counter: {type: test.counter}
