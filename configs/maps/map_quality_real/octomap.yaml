# Map backend "octomap" of the real-data map-quality study (vars.map=octomap), for the map under
# test and the reference alike; as configs/maps/map_quality/octomap.yaml at vars.voxel.
stages:
  map:
    type: map.octomap
    params: {resolution: "${voxel}", max_range: 6.0, unknown_is_occupied: false, edt_every: 4,
             save_bt: "map_${sensor}.bt"}
  reference_map:
    type: map.octomap
    params: {resolution: "${voxel}", max_range: 6.0, unknown_is_occupied: false, edt_every: 4}
