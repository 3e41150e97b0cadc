# Sensor variant "ground_truth": the ideal rendered z-depth (upper bound on map quality).
stages:
  map:
    inputs: {depth: camera.depth, info: camera.info, pose: camera.pose}
