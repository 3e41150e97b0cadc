# Start/goal pair A of the industrial_hall global-planning study (18.1 m apart): the start and goal
# of the mapping flight's leg A (configs/flights/industrial_hall_flights.yaml).
vars:
  start: [2.0, 2.0, 1.5]
  goal: [16.0, 13.5, 1.5]
