# Start/goal pair B of the industrial_hall global-planning study (26.4 m apart): the start and goal
# of the mapping flight's leg B (configs/flights/industrial_hall_flights.yaml).
vars:
  start: [3.0, 9.0, 1.5]
  goal: [28.0, 17.5, 1.5]
