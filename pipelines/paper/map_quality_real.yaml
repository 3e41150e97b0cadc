# Map quality (Table III) on real data: the TUM RGB-D fr1/rpy subset of ../shared/data (231
# Kinect frames with mocap poses, 320x240) integrated twice, side by side from the same frames:
# the full recorded depth into the reference map, and one real-data sensor variant
# (configs/sensors/real/: full | sparse | augmented | augmented_nearest) into the map under
# test. eval.map labels voxels with the reference (free / occupied / unobserved, its unobserved
# voxels left out) over the reference's bounds and compares the two TSDFs
# (docs/map-evaluation.md). The map backend (both maps) by vars.map: tsdf (default) or octomap
# (configs/maps/map_quality_real/).
#   augplan sweep pipelines/paper/map_quality_real.yaml -m vars.sensor=full,sparse,augmented,augmented_nearest \
#     --out out/map_quality_real --jobs 2
#   augplan collect out/map_quality_real --layout map_quality
# (docs/results.md, "Table III on real data (TUM fr1/rpy)").
# Frames: all of them (231; frame 147, without a mocap pose, dropped). configs/real_splits.yaml
# gives frames 0-139 of this subset to the network's training, 150-189 to its calibration and
# 196-231 to its validation; the map study is no network-tuning number, so it uses the whole
# sequence, training frames included: it is not a held-out measure of the network.
# World = the mocap frame of groundtruth.txt. Its z is about up: the reference mesh has the floor
# at z ~ 0, desk tops at 0.7-0.8 m, the ceiling at ~3 m, the camera at 1.4-1.6 m. The slices
# (slice_*.png, horizontal ESDF slices) are taken at vars.slice_z = 1.0 m: above the desks,
# through monitors, partitions and walls, below the camera.
description: Table III on real data — TUM fr1/rpy from a real-data sensor variant vs the full Kinect depth
# voxel: 5 cm. The scene is an office (desks, monitors, walls) seen from 1-4 m; at 2 m a 320x240
# pixel spans 8 mm, so a 5 cm voxel gets ~6x6 rays per frame, and the Kinect's axial noise (~6 mm
# at 2 m, ~2.6 cm at 4 m) stays below a voxel; 10 cm (the simulated study's) would blur the
# desk-top objects and monitor edges. The reference's bounds at 5 cm: ~5.5 x 6.3 x 3.4 m of mesh
# (floor to ceiling), 1.47 M block-aligned voxels, 18 % of them observed (the rest count in no rate).
# frames: max_frames of the dataset (0 = all) for tiny configurations; start: the first frame
# played. The held-out run maps only the network's validation segment (TUM frames 196-231): with
# require_pose the frame without a pose (147) is dropped, so that segment is start 195, frames 36.
vars: {sensor: sparse, map: tsdf, voxel: 0.05, start: 0, frames: 0, slice_z: 1.0, data: ../../../shared/data}
include:
  - ../../configs/sensors/real/${sensor}.yaml
  - ../../configs/maps/map_quality_real/${map}.yaml   # both maps: tsdf | octomap
seed: 11
stages:
  # Named "camera" so that the variants read camera.rgb/depth/info/pose, as the simulated ones.
  camera:
    type: dataset.tum
    params: {folder: "${data}/tum_fr1_rpy_subset", camera: fr1, width: 320, height: 240,
             require_pose: true, start: "${start}", max_frames: "${frames}"}
  reference_map:
    inputs: {depth: camera.depth, info: camera.info, pose: camera.pose}
  quality:
    type: eval.map
    # Labels and distances from the reference map (TSDF vs TSDF, as the simulated study);
    # region: the reference's bounds (eval.map's default with a reference and no bounds).
    inputs: {map: map.map, reference: reference_map.map}
    # rmse_band 0.1 m: inside the TSDF's truncation (3 voxels = 0.15 m at 5 cm), so that the
    # truncated free-space values in front of the band do not count, as the simulated study's
    # 0.2 m inside its 0.3 m truncation.
    params: {resolution: "${voxel}", rmse_band: 0.1}
