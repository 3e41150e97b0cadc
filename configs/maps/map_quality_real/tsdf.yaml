# Map backend "tsdf" of the real-data map-quality study (pipelines/paper/map_quality_real.yaml,
# vars.map=tsdf, the default), for the map under test and the reference alike: TSDF/ESDF at
# vars.voxel, returns up to 6 m, no planning spheres. A sibling of configs/maps/map_quality/
# because of the figure: the slices are taken at a height of the mocap frame (vars.slice_z).
stages:
  map:
    type: map.tsdf
    params: {voxel_size: "${voxel}", max_ray_length: 6.0, occupied_sphere_radius: 0.0,
             update_esdf_every: 4, save: "map_${sensor}.augmap",
             slice_png: "slice_${sensor}.png", slice_height: "${slice_z}"}
  reference_map:
    type: map.tsdf
    params: {voxel_size: "${voxel}", max_ray_length: 6.0, occupied_sphere_radius: 0.0,
             update_esdf_every: 4, slice_png: "slice_reference.png", slice_height: "${slice_z}"}
