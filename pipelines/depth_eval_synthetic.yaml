# Depth completion on HELD-OUT synthetic worlds (world seeds 901-903 were never used for
# training: tools/train/make_dataset.py trains on 1-32 and selects on 801-802). The paper's input:
# Kinect axial noise on the rendered depth, gradient sparsifier phi = 0.25, z <= 6 m; truth = the
# ideal rendered depth. complete.network vs complete.nearest vs complete.ip_basic, eval.depth each.
# tools/train/eval_synthetic.sh runs it for every layout x held-out seed and pools the metrics.
description: held-out synthetic worlds, network vs nearest vs ip_basic at phi 0.25
vars: {layout: four_rooms, world_seed: 901, views: 20, model: ../models/augplan_completion.onnx}
clock: {dt: 0.25}
seed: 23
stages:
  views:
    type: sim.random_viewpoints
    params: {layout: "${layout}", seed: "${world_seed}", count: "${views}", clearance: 0.3,
             height: [0.4, 2.2], pitch: [-20, 35], min_view_distance: 0.6}
  camera:
    type: sim.rgbd_camera
    inputs: {world: views.world, pose: views.pose}
    params: {width: 320, height: 240, hfov_deg: 69.4, max_depth: 40.0}
  kinect:   {type: sensor.kinect_noise, inputs: {depth: camera.depth}}
  sparse:   {type: sparsify.gradient, inputs: {rgb: camera.rgb, depth: kinect.depth}, params: {phi: 0.25, z_max: 6.0}}
  nearest:  {type: complete.nearest,  inputs: {rgb: camera.rgb, depth: sparse.depth}, params: {report_ms: false}}
  ip_basic: {type: complete.ip_basic, inputs: {rgb: camera.rgb, depth: sparse.depth}, params: {report_ms: false}}
  network:
    type: complete.network
    inputs: {rgb: camera.rgb, depth: sparse.depth}
    params: {model: "${model}", report_ms: false}
  eval_nearest:  {type: eval.depth, inputs: {prediction: nearest.depth,  truth: camera.depth, sparse: sparse.depth,
                                                                material: camera.material}}
  eval_ip_basic: {type: eval.depth, inputs: {prediction: ip_basic.depth, truth: camera.depth, sparse: sparse.depth,
                                                                material: camera.material}}
  eval_network:  {type: eval.depth, inputs: {prediction: network.depth,  truth: camera.depth, sparse: sparse.depth,
                                                                material: camera.material}}
  panels:
    type: viz.panels
    inputs: {rgb: camera.rgb, depth: sparse.depth, depth2: network.depth, depth3: camera.depth, depth4: nearest.depth}
    params: {folder: panels, every_n: 5, max_depth: 8.0, labels: [RGB, sparse (phi 0.25), network, ground truth, nearest],
             error: [depth2, depth3], max_error: 1.0}
