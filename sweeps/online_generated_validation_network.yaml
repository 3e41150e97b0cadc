# Choosing a completion network by online success on validation worlds (never test seeds):
# augmented depth, 4 families x 3 validation worlds (2000-2002) x the even pairs 0-10 = 72 cells.
# The candidate network is given by override, e.g.
#   augplan sweep --sweep sweeps/online_generated_validation_network.yaml \
#     perception.params.model=$PWD/out/finetune/augplan_completion.onnx --out out/val_network_finetune
#   augplan collect out/val_network_finetune --layout online
pipeline: ../pipelines/paper/online_planning.yaml
overrides: [vars.worlds=generated, vars.sensor=augmented]
grid:
  vars.family: [apartment, office, house, hall]
  vars.world: [2000, 2001, 2002]
  vars.pair: [0, 2, 4, 6, 8, 10]
trials: 1
