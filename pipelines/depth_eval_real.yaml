# Depth completion on the real validation frames of ../shared/data (beside the repository; paths
# here are relative to this file), the validation segments of configs/real_splits.yaml (nothing
# trains or tunes on them; tests/train/check_real_splits.py checks the indices): TUM fr1/rpy frames
# 196-231 (36 Kinect frames, registered colour), 7-Scenes redkitchen frames 25-49 (25 Kinect
# frames, colour not registered to depth), the Open3D TUM frame and the raw NYU-Depth-v2 frame
# (not registered), all at 320x240. Sparse input: the gradient sparsifier (phi = 0.25, z <= 6 m)
# on the real Kinect depth; truth = that raw depth (valid pixels).
description: real validation frames (TUM fr1/rpy, 7-Scenes, Open3D TUM + NYU raw), network vs nearest vs ip_basic at phi 0.25
vars: {model: ../models/augplan_completion.onnx, data: ../../shared/data}
seed: 5
stages:
  fr1:
    type: dataset.tum
    params: {folder: "${data}/tum_fr1_rpy_subset", camera: fr1, width: 320, height: 240, poses: none,
             start: 196, max_frames: 36}
  s7:
    type: dataset.7scenes
    params: {folder: "${data}/7scenes_redkitchen_50", width: 320, height: 240, poses: false,
             start: 25, max_frames: 25}
  tum:
    type: dataset.frames
    params: {folder: "${data}/open3d_rgbd_samples/other_formats", rgb: [TUM_color.png], depth: [TUM_depth.png],
             depth_scale: 0.0002, width: 320, height: 240}
  nyu:
    type: dataset.nyu_raw
    params: {folder: "${data}/open3d_rgbd_samples/other_formats", rgb: [NYU_color.ppm], depth: [NYU_depth.pgm],
             width: 320, height: 240}

  fr1_sparse:   {type: sparsify.gradient, inputs: {rgb: fr1.rgb, depth: fr1.depth}, params: {phi: 0.25, z_max: 6.0}}
  fr1_nearest:  {type: complete.nearest,  inputs: {rgb: fr1.rgb, depth: fr1_sparse.depth}, params: {report_ms: false}}
  fr1_ip_basic: {type: complete.ip_basic, inputs: {rgb: fr1.rgb, depth: fr1_sparse.depth}, params: {report_ms: false}}
  fr1_network:  {type: complete.network,  inputs: {rgb: fr1.rgb, depth: fr1_sparse.depth}, params: {model: "${model}", report_ms: false}}
  fr1_eval_nearest:  {type: eval.depth, inputs: {prediction: fr1_nearest.depth,  truth: fr1.depth, sparse: fr1_sparse.depth}}
  fr1_eval_ip_basic: {type: eval.depth, inputs: {prediction: fr1_ip_basic.depth, truth: fr1.depth, sparse: fr1_sparse.depth}}
  fr1_eval_network:  {type: eval.depth, inputs: {prediction: fr1_network.depth,  truth: fr1.depth, sparse: fr1_sparse.depth}}

  s7_sparse:    {type: sparsify.gradient, inputs: {rgb: s7.rgb, depth: s7.depth}, params: {phi: 0.25, z_max: 6.0}}
  s7_nearest:   {type: complete.nearest,  inputs: {rgb: s7.rgb, depth: s7_sparse.depth}, params: {report_ms: false}}
  s7_ip_basic:  {type: complete.ip_basic, inputs: {rgb: s7.rgb, depth: s7_sparse.depth}, params: {report_ms: false}}
  s7_network:   {type: complete.network,  inputs: {rgb: s7.rgb, depth: s7_sparse.depth}, params: {model: "${model}", report_ms: false}}
  s7_eval_nearest:  {type: eval.depth, inputs: {prediction: s7_nearest.depth,  truth: s7.depth, sparse: s7_sparse.depth}}
  s7_eval_ip_basic: {type: eval.depth, inputs: {prediction: s7_ip_basic.depth, truth: s7.depth, sparse: s7_sparse.depth}}
  s7_eval_network:  {type: eval.depth, inputs: {prediction: s7_network.depth,  truth: s7.depth, sparse: s7_sparse.depth}}

  tum_sparse:   {type: sparsify.gradient, inputs: {rgb: tum.rgb, depth: tum.depth}, params: {phi: 0.25, z_max: 6.0}}
  tum_nearest:  {type: complete.nearest,  inputs: {rgb: tum.rgb, depth: tum_sparse.depth}, params: {report_ms: false}}
  tum_ip_basic: {type: complete.ip_basic, inputs: {rgb: tum.rgb, depth: tum_sparse.depth}, params: {report_ms: false}}
  tum_network:  {type: complete.network,  inputs: {rgb: tum.rgb, depth: tum_sparse.depth}, params: {model: "${model}", report_ms: false}}
  tum_eval_nearest:  {type: eval.depth, inputs: {prediction: tum_nearest.depth,  truth: tum.depth, sparse: tum_sparse.depth}}
  tum_eval_ip_basic: {type: eval.depth, inputs: {prediction: tum_ip_basic.depth, truth: tum.depth, sparse: tum_sparse.depth}}
  tum_eval_network:  {type: eval.depth, inputs: {prediction: tum_network.depth,  truth: tum.depth, sparse: tum_sparse.depth}}

  nyu_sparse:   {type: sparsify.gradient, inputs: {rgb: nyu.rgb, depth: nyu.depth}, params: {phi: 0.25, z_max: 6.0}}
  nyu_nearest:  {type: complete.nearest,  inputs: {rgb: nyu.rgb, depth: nyu_sparse.depth}, params: {report_ms: false}}
  nyu_ip_basic: {type: complete.ip_basic, inputs: {rgb: nyu.rgb, depth: nyu_sparse.depth}, params: {report_ms: false}}
  nyu_network:  {type: complete.network,  inputs: {rgb: nyu.rgb, depth: nyu_sparse.depth}, params: {model: "${model}", report_ms: false}}
  nyu_eval_nearest:  {type: eval.depth, inputs: {prediction: nyu_nearest.depth,  truth: nyu.depth, sparse: nyu_sparse.depth}}
  nyu_eval_ip_basic: {type: eval.depth, inputs: {prediction: nyu_ip_basic.depth, truth: nyu.depth, sparse: nyu_sparse.depth}}
  nyu_eval_network:  {type: eval.depth, inputs: {prediction: nyu_network.depth,  truth: nyu.depth, sparse: nyu_sparse.depth}}

  panels:
    type: viz.panels
    inputs: {rgb: s7.rgb, depth: s7_sparse.depth, depth2: s7_network.depth, depth3: s7.depth, depth4: s7_nearest.depth}
    params: {folder: panels_real, every_n: 25, max_depth: 5.0, labels: [RGB, sparse (phi 0.25), network, Kinect depth, nearest],
             error: [depth2, depth3], max_error: 0.5}
