# Training data for the depth-completion network (docs/depth-completion.md, "Training"):
# random free-space views of one procedural world -> ideal RGB-D (ground truth) and the sparse
# inputs the network sees. The paper's input: Kinect axial noise (Nguyen et al. 2012) on the
# synthetic depth, then the gradient sparsifier (phi 0.25, z <= 6 m). For robustness (the paper's
# second limitation: raw dense input degraded its results) also uniform samples, the raw
# consumer-sensor model and the raw sensor cut at 10 m. Each stream goes to a raw .aprec
# recording that tools/train/dataset.py reads (no PNG decoder needed in Python).
# tools/train/make_dataset.py runs it over many (layout, world_seed) pairs.
description: depth-completion training frames from random viewpoints in one world
vars: {layout: four_rooms, world_seed: 1, views: 30}
clock: {dt: 0.25}
seed: 11
stages:
  views:
    type: sim.random_viewpoints
    params: {layout: "${layout}", seed: "${world_seed}", count: "${views}", clearance: 0.3,
             height: [0.4, 2.2], pitch: [-20, 35], min_view_distance: 0.6}
  camera:
    type: sim.rgbd_camera
    inputs: {world: views.world, pose: views.pose}
    params: {width: 320, height: 240, hfov_deg: 69.4, max_depth: 40.0}
  kinect:
    type: sensor.kinect_noise
    inputs: {depth: camera.depth}
  gradient:
    type: sparsify.gradient
    inputs: {rgb: camera.rgb, depth: kinect.depth}
    params: {phi: 0.25, z_max: 6.0}
  uniform:
    type: sparsify.uniform
    inputs: {depth: kinect.depth}
    params: {samples: 2000, z_max: 10.0}
  raw:
    type: sensor.rgbd_raw
    inputs: {depth: camera.depth, material: camera.material, rgb: camera.rgb}
  raw_cut:
    type: sparsify.range
    inputs: {depth: raw.depth}
    params: {z_min: 0.0, z_max: 10.0}
  # The network's prior channel: complete.nearest of each input (exactly what complete.network
  # computes at inference), recorded so that training needs no distance transform in Python.
  near_gradient: {type: complete.nearest, inputs: {rgb: camera.rgb, depth: gradient.depth}, params: {report_ms: false}}
  near_uniform:  {type: complete.nearest, inputs: {rgb: camera.rgb, depth: uniform.depth},  params: {report_ms: false}}
  near_raw:      {type: complete.nearest, inputs: {rgb: camera.rgb, depth: raw.depth},      params: {report_ms: false}}
  near_raw_cut:  {type: complete.nearest, inputs: {rgb: camera.rgb, depth: raw_cut.depth},  params: {report_ms: false}}
  rec_rgb:      {type: core.recorder, inputs: {in: camera.rgb},      params: {file: rgb.aprec}}
  rec_truth:    {type: core.recorder, inputs: {in: camera.depth},    params: {file: truth.aprec}}
  # Per-pixel material of the truth (augplan::Material), for train.py --textureless-weight.
  rec_material: {type: core.recorder, inputs: {in: camera.material}, params: {file: material.aprec}}
  rec_gradient: {type: core.recorder, inputs: {in: gradient.depth},  params: {file: gradient.aprec}}
  rec_uniform:  {type: core.recorder, inputs: {in: uniform.depth},   params: {file: uniform.aprec}}
  rec_raw:      {type: core.recorder, inputs: {in: raw.depth},       params: {file: raw.aprec}}
  rec_raw_cut:  {type: core.recorder, inputs: {in: raw_cut.depth},   params: {file: raw_cut.aprec}}
  rec_near_gradient: {type: core.recorder, inputs: {in: near_gradient.depth}, params: {file: gradient_nearest.aprec}}
  rec_near_uniform:  {type: core.recorder, inputs: {in: near_uniform.depth},  params: {file: uniform_nearest.aprec}}
  rec_near_raw:      {type: core.recorder, inputs: {in: near_raw.depth},      params: {file: raw_nearest.aprec}}
  rec_near_raw_cut:  {type: core.recorder, inputs: {in: near_raw_cut.depth},  params: {file: raw_cut_nearest.aprec}}
