# Map backend "tsdf" of the global-planning study (vars.map=tsdf, the default): the maps the
# mapping flight saved (configs/maps/hall/tsdf.yaml), the sensor's and the ground truth's.
stages:
  map:
    type: map.load
    params: {file: "${map_dir}/hall_${sensor}.augmap"}
  gt_map:
    type: map.load
    params: {file: "${map_dir}/hall_${gt_sensor}.augmap"}
