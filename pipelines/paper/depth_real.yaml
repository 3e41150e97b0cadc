# Table I, real rows: the depth-completion evaluation on the real frames in ../shared/data
# (7-Scenes, TUM, NYU raw) — pipelines/depth_eval_real.yaml.
description: Table I (real) — network vs nearest vs ip_basic on 7-Scenes, TUM and NYU raw frames
include: ../depth_eval_real.yaml
