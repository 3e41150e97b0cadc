# Map backend "octomap" of the industrial_hall mapping flight (vars.map=octomap): the same ray
# range as the "tsdf" backend (vars.max_ray adds surface and clears space), a 2 m distance field
# to measured obstacles. Writes <map_dir>/hall_<sensor>.bt (OctoMap binary, maximum likelihood),
# which configs/maps/global/octomap.yaml loads. The distance field is only needed at the end.
stages:
  map:
    type: map.octomap
    params: {resolution: "${voxel}", max_range: "${max_ray}", max_distance: 2.0, unknown_is_occupied: false,
             edt_every: 8, snapshot_every: 8, save_bt: "${map_dir}/hall_${sensor}.bt"}
