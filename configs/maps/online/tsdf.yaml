# Map backend "tsdf" of the online-planning study (vars.map=tsdf, the default): a voxblox-style
# TSDF + incremental ESDF at vars.voxel. Selected in pipelines/paper/online_planning.yaml.
# voxblox's planning spheres: unknown space within 3 m of the camera is an obstacle, within 1 m
# free (the frustum is too narrow near the camera to fly otherwise); returns beyond
# max_ray_length still carve free space. What each MapQuery answer means: docs/maps.md.
# esdf_min_distance 0.2 m (two voxels at the study's vars.voxel 0.1, the truncation is three: change
# it with vars.voxel, a band past the truncation fixes every voxel): with completed depth, free-space voxels
# average the truncation (0.30 m) with a few in-band updates of predicted surfaces that moved and land
# at 0.28-0.299 m; inside a fixed band of the full truncation they became ESDF sources at that value,
# so whole rooms read 0.3 m from an obstacle and a 0.35 m check could not enter them (validation
# worlds, augmented: timeouts 8 -> 2 of 72 trials with this band; docs/results.md).
stages:
  map:
    type: map.tsdf
    params: {voxel_size: "${voxel}", max_ray_length: 5.0, clearing_distance: 5.0,
             occupied_sphere_radius: 3.0, clear_sphere_radius: 1.0,
             esdf_min_distance: 0.2}
