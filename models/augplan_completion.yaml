format: augplan.depth_completion/1
description: >-
  augplan depth completion (tools/train/model.py, 255 k parameters): RGB + gradient-sparse depth
  + mask + nearest fill -> residual over the nearest fill + Laplace scale b (m). Trained on the CPU
  in three runs: 26925 steps from scratch (45.0 min on 2 cores) on 3072 synthetic frames (320x240)
  of 96 procedural worlds (four_rooms, industrial_hall, office_corridor, world seeds 1-32); then
  fine-tuned (train.py --init-onnx, BatchNorm statistics frozen, lr 5e-4) for 10513 steps (70.0
  min on 1 core) on 4352 frames of 320 generated train-seed worlds + the 96 built-in-layout
  worlds; then fine-tuned again for 14505 steps (55.0 min on 2 cores; out/train_mix + out/train_real,
  tools/train/README.md) on 2176 synthetic frames (160 generated train-seed worlds x 10 views + 48
  built-in-layout worlds x 12) mixed with the 140 real Kinect frames of the TUM fr1/rpy train
  segment (frames 0-139, configs/real_splits.yaml) at 35 % of the samples (input = the real depth
  sparsified, target = its valid pixels), with colour dropout (p 0.2: colour channels at their
  mean, see input.colour_free) and colour misregistration (p 0.3, up to 8 px). Inputs: Kinect
  noise + sparsify.gradient phi 0.25 (p 0.5), 2000 uniform samples, raw sensor, raw < 10 m
  (synthetic); gradient phi 0.25 (p 0.7) or 2000 uniform samples (real); loss L1 + Laplace NLL
  weighted by min(1, 3 m / z); batch 8, 128x192 crops, photometric randomization. Chosen on the
  synthetic validation worlds and the real calibration segment only (never the real validation
  segments). b calibrated per bin on the real calibration segments (calibration block).
  Metrics: docs/depth-completion.md, docs/results.md.
model: augplan_completion.onnx
z_max: 10.0
input:
  name: input
  width: 320
  height: 240
  multiple_of: 16
  on_size_mismatch: resize
  colour_free: true
  channels:
    - {source: red,   mean: 0.485, std: 0.229}
    - {source: green, mean: 0.456, std: 0.224}
    - {source: blue,  mean: 0.406, std: 0.225}
    - {source: sparse_depth}
    - {source: valid_mask}
    - {source: prior_nearest}
output:
  depth: {name: depth, mode: residual}
  laplace_scale: {name: b, min: 0.005}
calibration:
  fitted_on: "7scenes_redkitchen_50 frames 0-19; tum_fr1_rpy_subset frames 150-189 (pipelines/depth_calibration_real.yaml; unobserved pixels, 2274623 px), 2026-12-23"
  b: [0.0081417, 0.022156, 0.037728, 0.064466, 0.10704, 0.18046, 0.3098, 0.52059]
  scale: [1.2211, 1.3942, 1.3129, 1.2802, 1.0582, 1.0623, 1.1368, 0.99865]
