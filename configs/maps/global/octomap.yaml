# Map backend "octomap" of the global-planning study (vars.map=octomap): the .bt maps the mapping
# flight saved (configs/maps/hall/octomap.yaml), with their distance fields computed on load.
# Unknown space is an obstacle for the distance field, as RRT* and the judge treat it.
stages:
  map:
    type: map.octomap_load
    params: {file: "${map_dir}/hall_${sensor}.bt", max_distance: 2.0, unknown_is_occupied: true}
  gt_map:
    type: map.octomap_load
    params: {file: "${map_dir}/hall_${gt_sensor}.bt", max_distance: 2.0, unknown_is_occupied: true}
