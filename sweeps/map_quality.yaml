# Map quality (Table III): the four_rooms tour mapped from each sensor variant next to a reference
# map from ground-truth depth (pipelines/paper/map_quality.yaml). One cell per sensor; the map is
# deterministic given the seed, so one trial each (more trials only re-draw the sensor noise).
#   augplan sweep --sweep sweeps/map_quality.yaml --out out/map_quality
#   augplan collect out/map_quality --layout map_quality
pipeline: ../pipelines/paper/map_quality.yaml
grid:
  vars.sensor: [ground_truth, raw, raw_10m, sparse, augmented, augmented_nearest, augmented_ip_basic]
trials: 1
