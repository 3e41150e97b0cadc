// augplan rosbag — the parameters of dataset.rosbag.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "augplan/param_set.hpp"

namespace augplan::rosbag {

enum class PoseSource { Tf, Topic, None };
enum class Playback { FramePerTick, BagTime };

struct RosbagSourceParams {
  std::string bag;
  // Topics: the defaults are those of the TUM RGB-D bags (docs/datasets.md).
  std::string depth_topic = "/camera/depth/image";
  std::string colour_topic = "/camera/rgb/image_color";  // "" = no colour
  std::string info_topic = "/camera/depth/camera_info";  // "" = intrinsics from fx, fy, cx, cy
  PoseSource poses = PoseSource::Tf;
  std::string tf_topic = "/tf";
  std::string tf_static_topic = "/tf_static";  // optional in the bag
  std::string pose_topic;  // poses: topic
  std::string cloud_topic;  // "" = no clouds
  double cloud_tolerance = 0.05;  // s
  std::string world_frame = "world";
  std::string camera_frame;  // "" = the depth image's header.frame_id
  std::vector<double> camera_in_body{0, 0, 0, 0, 0, 0, 1};  // poses: topic; T_body_camera
  double colour_tolerance = 0.02;  // s
  // Whether the colour is registered to the depth (stamped frame 'camera' like the depth, else
  // 'colour_camera'; complete.network's colour: auto reads it). Unset: registered when the two
  // images' header.frame_id are equal, the ROS convention for registered depth.
  std::optional<bool> colour_registered;
  double pose_tolerance = 0.05;    // s
  double depth_unit = 0.001;       // m per 16UC1 unit (REP 118: mm)
  double max_depth = 0.0;          // m, 0 = no limit
  double start_time = 0.0;         // s after the first depth message
  double end_time = 0.0;           // s after the first depth message, 0 = to the end
  std::size_t stride = 1;
  std::size_t max_frames = 0;
  std::optional<double> fx, fy, cx, cy;
  std::vector<double> world_transform{0, 0, 0, 0, 0, 0, 1};
  bool bag_stamps = false;  // stamps: bag (else tick)
  Playback playback = Playback::FramePerTick;

  void validate() const;
  Eigen::Isometry3d T_world_dataset() const;
  Eigen::Isometry3d T_body_camera() const;
};

const ParamSet<RosbagSourceParams>& rosbag_source_params();

}  // namespace augplan::rosbag
