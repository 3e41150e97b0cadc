#include "rosbag_source.hpp"

#include <spdlog/logger.h>

#include "augplan/messages.hpp"
#include "augplan/ports.hpp"
#include "bag_session.hpp"

namespace augplan::rosbag {
namespace {

constexpr Output<RgbImage> kRgb{"rgb"};
constexpr Output<DepthImage> kDepth{"depth"};
constexpr Output<CameraInfo> kInfo{"info"};
constexpr Output<Pose> kPose{"pose"};
constexpr Output<PointCloud> kCloud{"cloud"};

class RosbagSource final : public Stage {
 public:
  explicit RosbagSource(StageContext& ctx)
      : ctx_(ctx), s_(open_session(rosbag_source_params().read(ctx.params()), true)), T_world_dataset_(s_->params.T_world_dataset()) {
    const auto& plan = s_->plan;
    ctx.log().info("{}: {} frames of {} depth messages ({} outside the time window, {} without colour, {} without pose)",
                   s_->params.bag, plan.frames.size(), plan.depth_messages, plan.outside_window, plan.without_colour,
                   plan.without_pose);
    if (plan.without_pose > 0) ctx.log().warn("first frame without pose: {}", plan.first_pose_failure);
  }

  void process(Io& io) override {
    const auto& frames = s_->plan.frames;
    if (next_ >= frames.size()) {
      io.end_of_stream();
      return;
    }
    if (s_->params.playback == Playback::BagTime) {
      const double t0 = frames.front().depth.stamp;
      if (frames[next_].depth.stamp - t0 > io.time() + 1e-9) return;  // not due yet
      // Frames overtaken by the clock within this tick are dropped: play the newest due one.
      while (next_ + 1 < frames.size() && frames[next_ + 1].depth.stamp - t0 <= io.time() + 1e-9) {
        ++next_;
        ++dropped_;
      }
    }
    emit(io, frames[next_++]);
    if (next_ >= frames.size()) io.end_of_stream();
  }

  void finish() override {
    const auto& plan = s_->plan;
    Metrics m;
    m.label("bag", s_->params.bag)
        .set("frames_emitted", static_cast<double>(emitted_))
        .set("depth_messages", static_cast<double>(plan.depth_messages))
        .set("skipped_outside_window", static_cast<double>(plan.outside_window))
        .set("skipped_without_colour", static_cast<double>(plan.without_colour))
        .set("skipped_without_pose", static_cast<double>(plan.without_pose))
        .set("dropped_by_clock", static_cast<double>(dropped_))
        .set("clouds_emitted", static_cast<double>(clouds_))
        .set("clouds_without_pose", static_cast<double>(clouds_without_pose_));
    ctx_.report(m);
  }

 private:
  void emit(Io& io, const PlannedFrame& f) {
    const RosbagSourceParams& p = s_->params;
    DepthFrame d;
    std::optional<ColourFrame> c;
    try {
      d = s_->reader->read_depth(p.depth_topic, f.depth.index, {p.depth_unit});
      if (f.colour) c = s_->reader->read_colour(p.colour_topic, *f.colour);
    } catch (const BagError& e) {
      throw std::runtime_error(e.what());
    }
    if (d.width != first_w_ && first_w_ != 0)
      throw std::runtime_error(p.bag + ": topic '" + p.depth_topic + "' message " + std::to_string(f.depth.index) + " is " +
                               std::to_string(d.width) + "x" + std::to_string(d.height) + " but the first frame was " +
                               std::to_string(first_w_) + "x" + std::to_string(first_h_) + "; expected one image size");
    first_w_ = d.width, first_h_ = d.height;
    if (c && (c->width != d.width || c->height != d.height))
      throw std::runtime_error(p.bag + ": topic '" + p.colour_topic + "' message " + std::to_string(*f.colour) + " is " +
                               std::to_string(c->width) + "x" + std::to_string(c->height) + ", the depth " +
                               std::to_string(d.width) + "x" + std::to_string(d.height) +
                               "; expected colour registered to depth (same size)");
    if (p.max_depth > 0)
      for (float& z : d.metres)
        if (z > p.max_depth) z = 0.0f;

    const double stamp = p.bag_stamps ? f.depth.stamp : io.time();
    if (c) {
      auto rgb = io.make<RgbImage>();
      rgb->stamp = stamp;
      rgb->image = Image<std::uint8_t>(c->width, c->height, 3);
      rgb->image.storage() = std::move(c->bgr);
      const bool registered = p.colour_registered.value_or(c->frame_id == d.frame_id);
      rgb->frame_id = registered ? "camera" : "colour_camera";  // the depth is always 'camera'

      kRgb.emit(io, rgb);
    }
    auto depth = io.make<DepthImage>();
    depth->stamp = stamp;
    depth->depth = Image<float>(d.width, d.height);
    depth->depth.storage() = std::move(d.metres);
    kDepth.emit(io, depth);

    const CameraIntrinsics k = s_->intrinsics_at(f.depth.stamp);
    auto info = io.make<CameraInfo>();
    info->stamp = stamp;
    info->width = d.width;
    info->height = d.height;
    info->fx = k.fx, info->fy = k.fy, info->cx = k.cx, info->cy = k.cy;
    kInfo.emit(io, info);
    if (f.T_world_camera) {
      auto pose = io.make<Pose>();
      pose->stamp = stamp;
      pose->T_parent_child = T_world_dataset_ * *f.T_world_camera;
      pose->frame_id = "world";
      pose->child_frame_id = "camera";
      kPose.emit(io, pose);
    }
    if (!p.cloud_topic.empty()) emit_cloud(io, f, stamp);
    ++emitted_;
  }

  void emit_cloud(Io& io, const PlannedFrame& f, double stamp) {
    const auto ref = s_->cloud_for(f.depth.stamp);
    if (!ref) return;
    const auto T = s_->pose_of(ref->frame_id, ref->stamp);
    if (!T && s_->params.poses != PoseSource::None) {
      ++clouds_without_pose_;
      return;
    }
    CloudFrame c;
    try {
      c = s_->reader->read_cloud(s_->params.cloud_topic, ref->index);
    } catch (const BagError& e) {
      throw std::runtime_error(e.what());
    }
    auto cloud = io.make<PointCloud>();
    cloud->stamp = stamp;
    cloud->points = std::move(c.points);
    cloud->T_world_sensor = T ? T_world_dataset_ * *T : T_world_dataset_;
    cloud->frame_id = c.frame_id;
    kCloud.emit(io, cloud);
    ++clouds_;
  }

  StageContext& ctx_;
  std::unique_ptr<BagSession> s_;
  Eigen::Isometry3d T_world_dataset_;
  std::size_t next_ = 0, emitted_ = 0, dropped_ = 0, clouds_ = 0, clouds_without_pose_ = 0;
  int first_w_ = 0, first_h_ = 0;
};

}  // namespace

StageSpec rosbag_source_spec() {
  StageSpec s = StageSpec::of<RosbagSource>(
      "dataset.rosbag",
      "Reads RGB-D frames from a ROS 1 bag: sensor_msgs/Image depth (16UC1 scaled by depth_unit, 32FC1 metres) "
      "and colour (rgb8, bgr8, mono8; nearest stamp within colour_tolerance), sensor_msgs/CameraInfo, and "
      "poses from /tf (+ /tf_static, chained world_frame -> ... -> camera_frame) or a PoseStamped / "
      "TransformStamped / Odometry topic, interpolated to the depth stamp (frames without a pose within "
      "pose_tolerance are skipped and counted). A drop-in replacement of dataset.tum / dataset.7scenes: one frame "
      "per tick (or playback: bag_time), ends after the last. Colour is B, G, R; depth in metres (0 = invalid); "
      "pose = T_world_camera of the optical frame.");
  s.outputs = {kRgb.declare("colour image, B, G, R (when colour_topic is set)"),
               kDepth.declare("z-depth in metres, 0 = invalid"),
               kInfo.declare("pinhole intrinsics of the depth images"),
               kPose.declare("T_world_camera (frame 'world', child 'camera'); absent with poses: none"),
               kCloud.declare("cloud_topic's points (sensor frame) with T_world_sensor at the cloud's stamp; "
                              "on the ticks of the frames it is paired with")};
  add_params(s, rosbag_source_params());
  s.checked_by([](const Params& p, PortTypes&) { open_session(rosbag_source_params().read(p), false); });
  return s;
}

}  // namespace augplan::rosbag
