# The hall maps of the global-planning study built by the OctoMap backend (.bt files next to the
# TSDF maps of global_maps.yaml, in <out>/maps/hall_<sensor>.bt):
#   augplan sweep --sweep sweeps/global_maps_octomap.yaml --out out/global_maps --jobs 2
#   augplan sweep --sweep sweeps/global_quick.yaml --out out/global_quick_octomap --jobs 2 vars.map=octomap
pipeline: ../pipelines/paper/hall_map.yaml
grid:
  vars.map: octomap
  vars.sensor: [lidar, raw, raw_10m, sparse, augmented, augmented_nearest]
  vars.map_dir: ../maps
trials: 1
