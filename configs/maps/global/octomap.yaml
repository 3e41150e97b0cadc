# Map backend "octomap" of the global-planning study (vars.map=octomap): the .bt maps the mapping
# flight saved (configs/maps/hall/octomap.yaml), with their distance fields computed on load.
# The same meaning as the "tsdf" maps (saved without the occupied sphere): the distance is to
# measured obstacles, and RRT* and the judge refuse unknown space through state() themselves.
# (With unknown_is_occupied: true every start next to space the mapping camera never saw is
# invalid: augmented, raw_10m and sparse then fail pair A with start_invalid.)
stages:
  map:
    type: map.octomap_load
    params: {file: "${map_dir}/hall_${sensor}.bt", max_distance: 2.0, unknown_is_occupied: false}
  gt_map:
    type: map.octomap_load
    params: {file: "${map_dir}/hall_${gt_sensor}.bt", max_distance: 2.0, unknown_is_occupied: false}
