# Map backend "octomap" of the map-quality study (vars.map=octomap), for the map under test and
# the reference map alike: 10 cm OctoMap, rays to 6 m, a distance field to measured obstacles
# only (unknown_is_occupied false, as the TSDF's ESDF without the occupied sphere). One
# difference in meaning: OctoMap clears space up to max_range along longer rays, where map.tsdf
# ignores returns beyond max_ray_length (docs/maps.md, "Backends").
stages:
  map:
    type: map.octomap
    params: {resolution: "${voxel}", max_range: 6.0, unknown_is_occupied: false, edt_every: 4,
             save_bt: "map_${sensor}.bt"}
  reference_map:
    type: map.octomap
    params: {resolution: "${voxel}", max_range: 6.0, unknown_is_occupied: false, edt_every: 4}
