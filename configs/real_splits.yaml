# Segments of the real RGB-D frames in ../shared/data by use (docs/depth-completion.md, "Real
# data"). Frame indices are those of the reader (dataset.tum frame k = line k of associated.txt,
# read without require_pose; dataset.7scenes frame k = the k-th frame file in sorted order), both
# ends inclusive. Split by contiguous segment, not by random frame, with a gap of 6-10 frames
# (2-3 s of fr1/rpy, whose frames are 0.1 s apart) between segments, so that no training frame is a
# near-copy of a calibration or validation frame.
#   train:        gradient steps (tools/train/make_dataset.py --real)
#   calibration:  fitting the Laplace scale's calibration (tools/train/calibrate.py) and monitoring
#                 during training; never trained on
#   validation:   reported numbers only (tools/train/eval_depth.py); nothing trains or tunes on them
# 7-Scenes (unregistered colour, another Kinect) and the Open3D single frames (TUM, NYU raw) are
# never trained on: they test the transfer to real sources the network has not seen.
tum_fr1_rpy_subset:
  train: [0, 139]
  calibration: [150, 189]
  validation: [196, 231]
7scenes_redkitchen_50:
  calibration: [0, 19]
  validation: [25, 49]
open3d_rgbd_samples:
  validation: [TUM, NYU]
