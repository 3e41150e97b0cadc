# Ten seconds on a 2 m circle at 0.5 m/s: the path length must approach 5 m.
clock: {dt: 0.1, duration: 10.0}
seed: 1
stages:
  path:
    type: example.circle_path
    params: {radius: 2.0, height: 1.2, speed: 0.5}
  length:
    type: example.path_length
    inputs: {pose: path.pose}
  record:
    type: core.recorder
    inputs: {in: path.pose}
    params: {file: poses.aprec}
