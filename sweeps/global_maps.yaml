# The maps of the global-planning study (Table II bottom), built once: one mapping flight of the
# industrial_hall per sensor variant (pipelines/paper/hall_map.yaml). Every cell writes its map
# and ESDF slice PNG to <out>/maps/hall_<sensor>.augmap, the folder global_quick.yaml /
# global_full.yaml read (vars.map_dir):
#   augplan sweep --sweep sweeps/global_maps.yaml --out out/global_maps --jobs 2
# lidar is the study's "ground truth" map (the paper's VLP-16 scan).
pipeline: ../pipelines/paper/hall_map.yaml
grid:
  vars.sensor: [lidar, raw, raw_10m, sparse, augmented, augmented_nearest]
  vars.map_dir: ../maps
trials: 1
