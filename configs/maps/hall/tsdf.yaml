# Map backend "tsdf" of the industrial_hall mapping flight (vars.map=tsdf, the default):
# pipelines/paper/hall_map.yaml. The hall is 30 m long: with a 10 m ray limit a camera carves
# almost nothing along the flight (its walls are farther away), so returns up to vars.max_ray
# (20 m) add surface and carve free space. Writes <map_dir>/hall_<sensor>.augmap, which
# configs/maps/global/tsdf.yaml loads.
stages:
  map:
    type: map.tsdf
    params: {voxel_size: "${voxel}", max_ray_length: "${max_ray}", clearing_distance: "${max_ray}",
             occupied_sphere_radius: 0.0,
             esdf_max_distance: 2.0, update_esdf_every: 8,
             save: "${map_dir}/hall_${sensor}.augmap", slice_png: "${map_dir}/hall_${sensor}_slice.png", slice_height: 1.5}
