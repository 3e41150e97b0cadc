format: augplan.depth_completion/1
description: >-
  augplan depth completion for SIMULATED sensors (the session-9 network; the real-sensor network is
  augplan_completion.onnx, which was fine-tuned from this one on real frames and costs
  online-planning success in simulation: 18 vs 21 of 24 validation-world trials, docs/results.md).
  Used by configs/sensors/augmented.yaml. (tools/train/model.py, 255 k parameters): RGB + gradient-sparse depth
  + mask + nearest fill -> residual over the nearest fill + Laplace scale b (m). Trained on the CPU
  in two runs: 26925 steps from scratch (45.0 min on 2 cores) on 3072 synthetic frames (320x240)
  of 96 procedural worlds (four_rooms, industrial_hall, office_corridor, world seeds 1-32), then
  fine-tuned (train.py --init-onnx, BatchNorm statistics frozen, lr 5e-4) for 10513 steps (70.0
  min on 1 core) on 4352 frames: 320 generated worlds of the train seeds (apartment, office,
  house, hall; configs/splits.yaml) + the 96 built-in-layout worlds, with photometric
  randomization. Inputs: Kinect noise + sparsify.gradient phi 0.25 (p 0.5), 2000 uniform samples,
  raw sensor, raw < 10 m; loss L1 + Laplace NLL weighted by min(1, 3 m / z); batch 8, 128x192
  crops. Chosen on validation worlds (seeds 2000-2002) only. Metrics: docs/results.md.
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
