# Map backend "octomap" of the online-planning study (vars.map=octomap): an OctoMap occupancy
# octree at vars.voxel with an incremental distance field (docs/octomap.md) and the "tsdf"
# backend's planning spheres with the same meaning: unknown space within 3 m of the camera is an
# obstacle (the occupied sphere, sticky until observed), within 1 m free (the clear sphere); rays
# clear space up to 5 m. What each MapQuery answer means: docs/maps.md.
# lazy_eval: the tree's inner nodes are updated only when the tree is read whole
# (saving); the snapshots answer from the distance field. The 84 four_rooms flights are identical
# with and without it; insertion 8.5 -> 6.2 ms per tick with ground truth, 11.7 -> 9.2 with
# augmented depth, at 1.7x the tree nodes (docs/results.md, "Map backends swapped").
# distance_through_unknown: false - distances in known voxels only, carried along them, as the
# "tsdf" backend's ESDF holds them (unknown voxels were 45 % of the voxels the distance waves
# visited): on the 84 four_rooms flights success unchanged (42/42, 41/42), distance field per
# tick 7.3 -> 4.0 ms with ground truth, 8.7 -> 5.6 ms with augmented depth (docs/results.md).
stages:
  map:
    type: map.octomap
    params: {resolution: "${voxel}", max_range: 5.0, max_distance: 2.0, unknown_is_occupied: false,
             occupied_sphere_radius: 3.0, clear_sphere_radius: 1.0, lazy_eval: true,
             distance_through_unknown: false}
