# Sensor variant "augmented": the "sparse" sensor completed by the shipped completion network (depth + Laplace scale, which map.tsdf turns into weights).
# Simulated sensor: the simulation network (models/augplan_completion_sim.*, trained on synthetic frames only; since
# session 18 two far-penalty fine-tunes of the session-9 network, each chosen on validation-world trials, docs/results.md).
# The real-sensor network (models/augplan_completion.*) lost against the session-9 network on validation worlds
# 2000-2002 (18 vs 21 of 24 online trials), so simulated studies use the simulation network (docs/depth-completion.md).
stages:
  noisy:
    type: sensor.kinect_noise
    inputs: {depth: camera.depth}
  sparse:
    type: sparsify.gradient
    inputs: {rgb: camera.rgb, depth: noisy.depth}
    params: {phi: 0.25, z_max: 6.0}
  perception:
    type: complete.network
    inputs: {rgb: camera.rgb, depth: sparse.depth}
    params: {model: ../../models/augplan_completion_sim.onnx, report_ms: false}
  map:
    inputs: {depth: perception.depth, info: camera.info, pose: camera.pose}
