# Sensor variant "augmented": the "sparse" sensor completed by the shipped completion network (depth + Laplace scale, which map.tsdf turns into weights).
# Simulated sensor: the half-resolution simulation network (models/augplan_completion_sim_half.*, trained on synthetic
# frames only; its card's input.downscale 2 runs it on 160x120, docs/depth-completion.md). Since session 19 it replaces the
# full-size simulation network (models/augplan_completion_sim.*), over which it was chosen on validation-world trials
# (docs/results.md); the real-sensor network (models/augplan_completion.*) lost against the simulation network on
# validation worlds 2000-2002 (18 vs 21 of 24 online trials), so simulated studies use a simulation network.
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
    params: {model: ../../models/augplan_completion_sim_half.onnx, report_ms: false}
  map:
    inputs: {depth: perception.depth, info: camera.info, pose: camera.pose}
