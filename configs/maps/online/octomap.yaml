# Map backend "octomap" of the online-planning study (vars.map=octomap): an OctoMap occupancy
# octree at vars.voxel with an incremental distance field (docs/octomap.md) and the "tsdf"
# backend's planning spheres with the same meaning: unknown space within 3 m of the camera is an
# obstacle (the occupied sphere, sticky until observed), within 1 m free (the clear sphere); rays
# clear space up to 5 m. What each MapQuery answer means: docs/maps.md.
stages:
  map:
    type: map.octomap
    params: {resolution: "${voxel}", max_range: 5.0, max_distance: 2.0, unknown_is_occupied: false,
             occupied_sphere_radius: 3.0, clear_sphere_radius: 1.0}
