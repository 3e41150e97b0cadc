format: augplan.depth_completion/1
description: >-
  augplan depth completion for SIMULATED sensors (session 18; the real-sensor network is
  augplan_completion.onnx). Used by configs/sensors/augmented.yaml. (tools/train/model.py, 255 k
  parameters): RGB + gradient-sparse depth + mask + nearest fill -> residual over the nearest fill
  + Laplace scale b (m). Trained on the CPU in four runs: 26925 steps from scratch (45.0 min on 2
  cores) on 3072 synthetic frames (320x240) of 96 procedural worlds (four_rooms, industrial_hall,
  office_corridor, world seeds 1-32); fine-tuned (train.py --init-onnx, BatchNorm statistics
  frozen) for 10513 steps (lr 5e-4, 70.0 min on 1 core) on 4352 frames of 320 generated
  train-split worlds (apartment, office, house, hall; configs/splits.yaml) + the 96 built-in-layout
  worlds (the session-9 network); for 41378 steps (lr 5e-4, --far-penalty 2: an over-estimate at
  truth <= 3 m counts twice in the L1, seed 17, 75 min on 2 threads) on 5376 frames of 480 fresh
  train-split worlds (1320-1799) + the built-in layouts (the session-17 network); and for 31032
  steps (lr 3e-4, --far-penalty 3, seed 18, 55 min on 2 threads) on 7376 frames: 200 fresh
  train-split worlds (1800-1999) added to those. Photometric randomization throughout. Inputs:
  Kinect noise + sparsify.gradient phi 0.25 (p 0.5), 2000 uniform samples, raw sensor, raw < 10 m;
  loss L1 + Laplace NLL weighted by min(1, 3 m / z); batch 8, 128x192 crops. Each fine-tune chosen
  over its predecessor on validation worlds only (2000-2020; docs/results.md).
model: augplan_completion_sim.onnx
z_max: 10.0
input:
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
