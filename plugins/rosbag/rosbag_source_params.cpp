#include "rosbag_source_params.hpp"

#include <cmath>

namespace augplan::rosbag {
namespace {

Eigen::Isometry3d from_pose7(const std::vector<double>& v, const char* key) {
  Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
  if (std::abs(q.norm() - 1.0) > 1e-3)
    throw ParamError(key, "quaternion [qx, qy, qz, qw] must have unit norm, got norm " + std::to_string(q.norm()));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return T;
}

}  // namespace

const ParamSet<RosbagSourceParams>& rosbag_source_params() {
  using P = RosbagSourceParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("bag", &P::bag).as_path().describe("ROS 1 bag file (.bag, indexed)")
      .bind("depth_topic", &P::depth_topic).describe("sensor_msgs/Image depth, 16UC1 or 32FC1; one frame per message")
      .bind("colour_topic", &P::colour_topic).describe("sensor_msgs/Image colour (rgb8, bgr8, mono8); \"\" = no colour")
      .bind("info_topic", &P::info_topic)
      .describe("sensor_msgs/CameraInfo of the depth images; \"\" = give fx, fy, cx, cy")
      .bind_choice("poses", &P::poses, {{"tf", PoseSource::Tf}, {"topic", PoseSource::Topic}, {"none", PoseSource::None}})
      .describe("tf: world_frame -> camera_frame through /tf (+ /tf_static); topic: pose_topic (PoseStamped, "
                "TransformStamped or Odometry) times camera_in_body; none: frames without pose")
      .bind("tf_topic", &P::tf_topic).describe("tf2_msgs/TFMessage topic of the moving frames")
      .bind("tf_static_topic", &P::tf_static_topic).describe("tf2_msgs/TFMessage topic of the fixed frames (may be absent)")
      .bind("pose_topic", &P::pose_topic).describe("poses: topic; the pose of the body the camera is mounted on")
      .bind("cloud_topic", &P::cloud_topic)
      .describe("sensor_msgs/PointCloud2 (float32 x, y, z); the cloud nearest each frame within cloud_tolerance "
                "is emitted on `cloud` with its sensor pose; \"\" = none")
      .bind("cloud_tolerance", &P::cloud_tolerance).range(0, 10).in("s")
      .describe("largest depth/cloud stamp difference that pairs them")
      .bind("world_frame", &P::world_frame).describe("tf frame the poses are expressed in")
      .bind("camera_frame", &P::camera_frame).describe("tf frame of the depth camera's optical frame; \"\" = the depth header's frame_id")
      .bind("camera_in_body", &P::camera_in_body).with_length(7)
      .describe("poses: topic; T_body_camera as [tx, ty, tz, qx, qy, qz, qw]")
      .bind("colour_tolerance", &P::colour_tolerance).range(0, 10).in("s")
      .describe("largest depth/colour stamp difference that pairs them (nearest colour image)")
      .bind("colour_registered", &P::colour_registered)
      .describe("colour registered to the depth (rgb frame_id 'camera', else 'colour_camera'); unset: when the "
                "colour and depth headers name the same frame_id")
      .bind("pose_tolerance", &P::pose_tolerance).range(0, 10).in("s")
      .describe("poses are interpolated between samples within this of the image stamp on both sides; else the frame is skipped")
      .bind("depth_unit", &P::depth_unit).range(1e-9, 1).in("m").describe("metres per unit of 16UC1 depth (REP 118: 0.001)")
      .bind("max_depth", &P::max_depth).at_least(0).in("m").describe("depth beyond this becomes invalid (0); 0 = no limit")
      .bind("start_time", &P::start_time).at_least(0).in("s").describe("skip depth messages earlier than this after the first")
      .bind("end_time", &P::end_time).at_least(0).in("s").describe("skip depth messages later than this after the first; 0 = none")
      .bind("stride", &P::stride).at_least(1).describe("play every stride-th frame")
      .bind("max_frames", &P::max_frames).describe("play at most this many frames; 0 = all")
      .bind("fx", &P::fx).in("px").describe("override focal length x (give fx, fy, cx, cy together)")
      .bind("fy", &P::fy).in("px").describe("override focal length y")
      .bind("cx", &P::cx).in("px").describe("override principal point x")
      .bind("cy", &P::cy).in("px").describe("override principal point y")
      .bind("world_transform", &P::world_transform).with_length(7)
      .describe("T_world_dataset as [tx, ty, tz, qx, qy, qz, qw], applied to every pose")
      .bind_choice("stamps", &P::bag_stamps, {{"tick", false}, {"bag", true}})
      .describe("message stamps: tick = simulated time of the tick; bag = the depth image's header stamp")
      .bind_choice("playback", &P::playback, {{"frame_per_tick", Playback::FramePerTick}, {"bag_time", Playback::BagTime}})
      .describe("frame_per_tick: one frame per tick; bag_time: a frame when the clock reaches its time since the first "
                "(frames overtaken within one tick are dropped and counted)");
  return set;
}

void RosbagSourceParams::validate() const {
  const int given = fx.has_value() + fy.has_value() + cx.has_value() + cy.has_value();
  if (given != 0 && given != 4)
    throw ParamError(fx ? "fx" : "fy", "give all of fx, fy, cx, cy to override the intrinsics, or none");
  if (given == 4 && !(*fx > 0 && *fy > 0)) throw ParamError("fx", "focal lengths must be positive");
  if (given == 0 && info_topic.empty()) throw ParamError("info_topic", "give an info_topic or fx, fy, cx, cy");
  if (depth_topic.empty()) throw ParamError("depth_topic", "must name the depth image topic");
  if (poses == PoseSource::Topic && pose_topic.empty()) throw ParamError("pose_topic", "poses: topic needs a pose_topic");
  if (poses == PoseSource::Tf && tf_topic.empty()) throw ParamError("tf_topic", "poses: tf needs a tf_topic");
  if (end_time > 0 && end_time <= start_time) throw ParamError("end_time", "must be after start_time (or 0)");
  T_world_dataset();
  T_body_camera();
}

Eigen::Isometry3d RosbagSourceParams::T_world_dataset() const { return from_pose7(world_transform, "world_transform"); }
Eigen::Isometry3d RosbagSourceParams::T_body_camera() const { return from_pose7(camera_in_body, "camera_in_body"); }

}  // namespace augplan::rosbag
