format: augplan.depth_completion/1
description: >-
  augplan depth completion for SIMULATED sensors at HALF resolution (session 19; card
  input.downscale 2: complete.network runs it on 160x120 of a 320x240 frame, 4.9 ms per frame in
  the main job on one core against 10.9 ms for the full-size simulation network
  augplan_completion_sim.onnx; the real-sensor network is augplan_completion.onnx). Used by
  configs/sensors/augmented.yaml.
  (tools/train/model.py, 255 k parameters, unchanged): RGB + gradient-sparse depth + mask + nearest
  fill at 1/2 -> residual over the full-resolution nearest fill (upsampled bilinearly) + Laplace
  scale b (m). The session-18 simulation network fine-tuned by train.py --downscale 2 (the input
  built as the stage builds it, the loss at full resolution; --init-onnx, BatchNorm statistics
  frozen) for 26980 steps (lr 5e-4, --far-penalty 3, seed 19, 50 min on 2 threads, batch 8,
  192x256 crops) on 7376 frames of 680 generated train-split worlds (1320-1999) + the built-in
  layouts, photometric randomization; chosen over the full-size network on 144 validation trials
  (worlds 2021-2026; docs/results.md, rule 7).
model: augplan_completion_sim_half.onnx
z_max: 10.0
input:
  downscale: 2
  name: input
  width: 320
  height: 240
  multiple_of: 16
  on_size_mismatch: resize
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
