# Start/goal pair B of the industrial_hall global-planning study (26.2 m apart): the start of the
# mapping flight's leg B and a goal 0.5 m short of (toward the hall) its end (28, 17.5): at the
# flight's end the lidar map has only 0.47 m to the shelf at y = 18.05, so the flight's own end
# was invalid at the study's 0.5 m radius (configs/flights/industrial_hall_flights.yaml).
vars:
  start: [3.0, 9.0, 1.5]
  goal: [28.0, 17.0, 1.5]
