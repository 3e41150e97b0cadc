# Seeds of generated worlds by use (docs/worlds.md, "Splits"). The ranges are inclusive, the same
# for every family (apartment, office, house, hall), and disjoint. Training data comes from train
# seeds only; choices of parameters and designs (planner, network, thresholds) are made on
# validation seeds; reported numbers of generated worlds come from test seeds, which nothing
# trains or tunes on. The built-in layouts (four_rooms, industrial_hall, office_corridor) stay as
# named cases outside these splits. tests/sim/test_splits.cpp checks that the sweeps and the
# training-set tool keep to them.
train: [1000, 1999]
validation: [2000, 2099]
test: [3000, 3099]
