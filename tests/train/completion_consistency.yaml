# tests/train: a few views of one generated train-split world, the paper's sparse input and
# complete.network with the model given by vars.model (its card's downscale), each stream recorded,
# so that check_completion.py can compare train.py's composition with the stage's output.
description: complete.network's output next to its inputs, for comparing with train.py
vars: {model: model.onnx, views: 3}
clock: {dt: 0.25}
seed: 5
stages:
  views:
    type: sim.random_viewpoints
    params: {layout: four_rooms, seed: 1000, count: "${views}", clearance: 0.3,
             height: [0.4, 2.2], pitch: [-20, 35], min_view_distance: 0.6, generator: office}
  camera:
    type: sim.rgbd_camera
    inputs: {world: views.world, pose: views.pose}
    params: {width: 320, height: 240, hfov_deg: 69.4, max_depth: 40.0}
  kinect: {type: sensor.kinect_noise, inputs: {depth: camera.depth}}
  gradient:
    type: sparsify.gradient
    inputs: {rgb: camera.rgb, depth: kinect.depth}
    params: {phi: 0.25, z_max: 6.0}
  near: {type: complete.nearest, inputs: {rgb: camera.rgb, depth: gradient.depth}, params: {report_ms: false}}
  net:
    type: complete.network
    inputs: {rgb: camera.rgb, depth: gradient.depth}
    params: {model: "${model}", keep_measured: false, report_ms: false}
  rec_rgb:      {type: core.recorder, inputs: {in: camera.rgb},     params: {file: rgb.aprec}}
  rec_gradient: {type: core.recorder, inputs: {in: gradient.depth}, params: {file: gradient.aprec}}
  rec_near:     {type: core.recorder, inputs: {in: near.depth},     params: {file: gradient_nearest.aprec}}
  rec_net:      {type: core.recorder, inputs: {in: net.depth},      params: {file: network.aprec}}
