# Real-data sensor variant "full": the Kinect depth as recorded, every valid pixel (the input of
# the reference map; as the map under test it gives the sanity row FP = FN = 0, coverage 100 %).
stages:
  map:
    inputs: {depth: camera.depth, info: camera.info, pose: camera.pose}
