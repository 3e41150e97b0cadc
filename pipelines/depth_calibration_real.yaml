# Calibration of complete.network's Laplace scale b on real Kinect frames (docs/depth-completion.md,
# "Calibration"): the calibration segments of configs/real_splits.yaml (never trained on, never
# used for reported numbers): TUM fr1/rpy frames 150-189 (registered colour) and 7-Scenes
# redkitchen frames 0-19 (colour not registered to depth), at 320x240. Sparse input: the gradient
# sparsifier (phi = 0.25, z <= 6 m) on the real depth; the network with calibration: none (the raw
# b the calibration is fitted to); truth = the real depth (valid pixels). tools/train/calibrate.py
# runs it (setting vars.*_start / vars.*_frames from configs/real_splits.yaml and vars.model /
# vars.card), pools the calib.bin* of both eval stages and writes the card's calibration block;
# with --check it runs again with vars.calibration=card to show the calibrated errors.
# Paths are relative to this file (../shared/data lies beside the repository).
description: real calibration frames (TUM fr1/rpy, 7-Scenes), raw Laplace scale of the network vs the real depth error
vars: {model: ../models/augplan_completion.onnx, card: ../models/augplan_completion.yaml, data: ../../shared/data,
       tum_start: 150, tum_frames: 40, s7_start: 0, s7_frames: 20, calibration: none}
seed: 5
stages:
  fr1:
    type: dataset.tum
    params: {folder: "${data}/tum_fr1_rpy_subset", camera: fr1, width: 320, height: 240, poses: none,
             start: "${tum_start}", max_frames: "${tum_frames}"}
  s7:
    type: dataset.7scenes
    params: {folder: "${data}/7scenes_redkitchen_50", width: 320, height: 240, poses: false,
             start: "${s7_start}", max_frames: "${s7_frames}"}

  fr1_sparse:  {type: sparsify.gradient, inputs: {rgb: fr1.rgb, depth: fr1.depth}, params: {phi: 0.25, z_max: 6.0}}
  fr1_network: {type: complete.network, inputs: {rgb: fr1.rgb, depth: fr1_sparse.depth},
                params: {model: "${model}", card: "${card}", calibration: "${calibration}", report_ms: false}}
  fr1_eval:    {type: eval.depth, inputs: {prediction: fr1_network.depth, truth: fr1.depth, sparse: fr1_sparse.depth}}

  s7_sparse:   {type: sparsify.gradient, inputs: {rgb: s7.rgb, depth: s7.depth}, params: {phi: 0.25, z_max: 6.0}}
  s7_network:  {type: complete.network, inputs: {rgb: s7.rgb, depth: s7_sparse.depth},
                params: {model: "${model}", card: "${card}", calibration: "${calibration}", report_ms: false}}
  s7_eval:     {type: eval.depth, inputs: {prediction: s7_network.depth, truth: s7.depth, sparse: s7_sparse.depth}}
