# Table III with each map backend (configs/maps/map_quality/{tsdf,octomap}.yaml): the map under
# test and its reference map are built by the same backend from the same frames.
#   augplan sweep --sweep sweeps/backends_map_quality.yaml --out out/backends_map_quality --jobs 2
#   augplan collect out/backends_map_quality --layout map_quality --row-key vars.map,vars.sensor
pipeline: ../pipelines/paper/map_quality.yaml
grid:
  vars.map: [tsdf, octomap]
  vars.sensor: [ground_truth, raw_10m, sparse, augmented, augmented_nearest]
trials: 1
