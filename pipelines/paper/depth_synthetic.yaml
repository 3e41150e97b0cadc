# Table I, synthetic rows: the depth-completion evaluation on held-out worlds
# (pipelines/depth_eval_synthetic.yaml; tools/train/eval_synthetic.sh pools all layouts x seeds).
#   augplan run pipelines/paper/depth_synthetic.yaml vars.layout=industrial_hall vars.world_seed=902
description: Table I (synthetic) — network vs nearest vs ip_basic on held-out worlds
include: ../depth_eval_synthetic.yaml
