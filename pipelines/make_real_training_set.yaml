# Real-domain training frames for the depth-completion network (issue 16, docs/depth-completion.md
# "Real data"): the paper's protocol on NYU applied to the real Kinect frames of ../shared/data —
# input = the real depth sparsified (gradient sparsifier phi 0.25, z <= 6 m, the study's input; and
# 2000 uniform samples), target = the real depth's valid pixels. No noise is added: the sensor is
# real. tools/train/make_dataset.py --real runs it per segment of configs/real_splits.yaml
# (vars.start / vars.frames); the recordings have the streams of make_training_set.yaml that a real
# frame can give (no raw-sensor model: the raw depth is the target itself).
description: real RGB-D frames (TUM fr1/rpy segment) -> sparse inputs, nearest priors and targets
vars: {data: ../../shared/data, folder: tum_fr1_rpy_subset, start: 0, frames: 0}
seed: 11
stages:
  real:
    type: dataset.tum
    params: {folder: "${data}/${folder}", camera: fr1, width: 320, height: 240, poses: none,
             start: "${start}", max_frames: "${frames}"}
  gradient:
    type: sparsify.gradient
    inputs: {rgb: real.rgb, depth: real.depth}
    params: {phi: 0.25, z_max: 6.0}
  uniform:
    type: sparsify.uniform
    inputs: {depth: real.depth}
    params: {samples: 2000, z_max: 10.0}
  near_gradient: {type: complete.nearest, inputs: {rgb: real.rgb, depth: gradient.depth}, params: {report_ms: false}}
  near_uniform:  {type: complete.nearest, inputs: {rgb: real.rgb, depth: uniform.depth},  params: {report_ms: false}}
  rec_rgb:      {type: core.recorder, inputs: {in: real.rgb},      params: {file: rgb.aprec}}
  rec_truth:    {type: core.recorder, inputs: {in: real.depth},    params: {file: truth.aprec}}
  rec_gradient: {type: core.recorder, inputs: {in: gradient.depth},  params: {file: gradient.aprec}}
  rec_uniform:  {type: core.recorder, inputs: {in: uniform.depth},   params: {file: uniform.aprec}}
  rec_near_gradient: {type: core.recorder, inputs: {in: near_gradient.depth}, params: {file: gradient_nearest.aprec}}
  rec_near_uniform:  {type: core.recorder, inputs: {in: near_uniform.depth},  params: {file: uniform_nearest.aprec}}
