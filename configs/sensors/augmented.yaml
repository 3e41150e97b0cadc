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
    # measured_min_scale: measured pixels keep the card's minimum Laplace scale, not the network's b
    # (their depth is the measurement); chosen in session 22 on validation worlds 2027-2036, 240
    # trials: 225 successes against 220 (collisions 9 against 14; docs/results.md, "Session 22").
    params: {model: ../../models/augplan_completion_sim_half.onnx, report_ms: false, measured_min_scale: true}
  map:
    inputs: {depth: perception.depth, info: camera.info, pose: camera.pose}
