# Map backend "tsdf" of the online-planning study (vars.map=tsdf, the default): a voxblox-style
# TSDF + incremental ESDF at vars.voxel. Selected in pipelines/paper/online_planning.yaml.
# voxblox's planning spheres: unknown space within 3 m of the camera is an obstacle, within 1 m
# free (the frustum is too narrow near the camera to fly otherwise); returns beyond
# max_ray_length still carve free space. What each MapQuery answer means: docs/maps.md.
stages:
  map:
    type: map.tsdf
    params: {voxel_size: "${voxel}", max_ray_length: 5.0, clearing_distance: 5.0,
             occupied_sphere_radius: 3.0, clear_sphere_radius: 1.0}
