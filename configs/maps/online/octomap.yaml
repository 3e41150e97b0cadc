# Map backend "octomap" of the online-planning study (vars.map=octomap): an OctoMap occupancy
# octree at vars.voxel with an incremental distance field (docs/octomap.md), the same planning spheres as the
# "tsdf" backend: unknown space is an obstacle for the distance field (unknown_is_occupied: the
# occupied sphere without a radius limit) and within 1 m of the camera assumed free (the clear
# sphere); rays clear space up to 5 m. What each MapQuery answer means: docs/maps.md.
stages:
  map:
    type: map.octomap
    params: {resolution: "${voxel}", max_range: 5.0, max_distance: 2.0, unknown_is_occupied: true,
             clear_sphere_radius: 1.0}
