# Map backend "tsdf" of the map-quality study (vars.map=tsdf, the default), for the map under
# test and the reference map alike: 10 cm TSDF/ESDF, returns up to 6 m, no planning spheres
# (what was measured is compared, not the planning crust). Selected in
# pipelines/paper/map_quality.yaml.
stages:
  map:
    type: map.tsdf
    params: {voxel_size: "${voxel}", max_ray_length: 6.0, occupied_sphere_radius: 0.0,
             update_esdf_every: 4, save: "map_${sensor}.augmap", slice_png: "slice_${sensor}.png"}
  reference_map:
    type: map.tsdf
    params: {voxel_size: "${voxel}", max_ray_length: 6.0, occupied_sphere_radius: 0.0,
             update_esdf_every: 4}
