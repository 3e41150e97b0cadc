#include "rosbag_writer_stage.hpp"

#include <spdlog/logger.h>

#include <cmath>
#include <filesystem>

#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "bag_writer.hpp"
#include "map_export.hpp"
#include "ply_mesh.hpp"

namespace augplan::rosbag {
namespace {

constexpr Input<DepthImage> kDepth{"depth"};
constexpr Input<DepthImage> kCompleted{"completed"};
constexpr Input<RgbImage> kRgb{"rgb"};
constexpr Input<CameraInfo> kInfo{"info"};
constexpr Input<Pose> kCameraPose{"pose"};
constexpr Input<Pose> kVehicle{"vehicle"};
constexpr Input<PointCloud> kCloud{"cloud"};
constexpr Input<MapHandle> kMap{"map"};

struct RosbagWriterParams {
  std::string bag = "run.bag";
  std::string prefix;  // "" = the default topic names below
  std::string world_frame = "world";
  std::string camera_frame = "camera";
  std::string vehicle_frame = "base_link";
  double map_period = 0.0;   // s between map clouds; 0 = only at the end
  double path_period = 1.0;  // s between Path messages (and at the end)
  bool esdf = true;          // the map's distance as a second cloud
  double esdf_max_distance = 2.0;  // m, ESDF cloud: voxels up to this distance
  bool lz4 = false;
  std::optional<std::string> mesh_ply;  // read at the end, e.g. map.tsdf's mesh_file
};

const ParamSet<RosbagWriterParams>& rosbag_writer_params() {
  using P = RosbagWriterParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("bag", &P::bag).as_output_path().describe("bag file written (atomically, at the end of the run)")
      .bind("prefix", &P::prefix).describe("prepended to every topic name (e.g. /run1)")
      .bind("world_frame", &P::world_frame).describe("tf frame of world-frame data")
      .bind("camera_frame", &P::camera_frame).describe("tf frame of the camera's optical frame (images, CameraInfo)")
      .bind("vehicle_frame", &P::vehicle_frame).describe("tf frame of the vehicle body")
      .bind("map_period", &P::map_period).at_least(0).in("s").describe("map clouds every this much time; 0 = at the end only")
      .bind("path_period", &P::path_period).at_least(0).in("s").describe("nav_msgs/Path every this much time; 0 = at the end only")
      .bind("esdf", &P::esdf).describe("also write the map's ESDF as a cloud with field 'distance'")
      .bind("esdf_max_distance", &P::esdf_max_distance).range(0, 100).in("m").describe("ESDF cloud: voxels up to this distance")
      .bind("lz4", &P::lz4).describe("LZ4-compress the bag's chunks")
      .bind("mesh_ply", &P::mesh_ply).as_output_path()
      .describe("PLY mesh read at the end of the run (map.tsdf's mesh_file, written before this stage finishes) "
                "-> /augplan/mesh as a visualization_msgs/Marker triangle list");
  return set;
}

class RosbagWriter final : public Stage {
 public:
  explicit RosbagWriter(StageContext& ctx)
      : ctx_(ctx), p_(rosbag_writer_params().read(ctx.params())), bag_(make_bag(p_)) {}

  void process(Io& io) override {
    try {
      write_tick(io);
    } catch (const BagError& e) {
      throw std::runtime_error(e.what());
    }
  }

  void finish() override {
    try {
      if (!camera_path_.empty()) bag_->path(topic("/augplan/camera_path"), last_stamp_, p_.world_frame, camera_path_);
      if (!vehicle_path_.empty()) bag_->path(topic("/augplan/vehicle_path"), last_stamp_, p_.world_frame, vehicle_path_);
      if (map_) write_map(*map_, last_stamp_);
      if (p_.mesh_ply) write_mesh(*p_.mesh_ply);
      bag_->close();
    } catch (const BagError& e) {
      ctx_.log().error("{}", e.what());
      throw std::runtime_error(e.what());
    }
    Metrics m;
    m.label("bag", p_.bag);
    for (const char* t : {"/camera/depth/image", "/camera/rgb/image_color", "/augplan/completed_depth", "/tf",
                          "/augplan/map/occupied", "/augplan/mesh"})
      m.set(std::string("messages") + t, static_cast<double>(bag_->count(topic(t))));
    ctx_.report(m);
  }

 private:
  static std::unique_ptr<BagWriter> make_bag(const RosbagWriterParams& p) {
    try {
      return std::make_unique<BagWriter>(p.bag, p.lz4);
    } catch (const BagError& e) {
      throw ParamError("bag", e.what());
    }
  }
  std::string topic(const std::string& name) const { return p_.prefix + name; }

  void write_depth(const std::string& base, const DepthImage& d) {
    bag_->depth(topic(base), d.stamp, p_.camera_frame, d.depth.width(), d.depth.height(), d.depth.data());
    if (d.confidence && d.confidence->same_size(d.depth))
      bag_->depth(topic(base + "/" + (d.confidence_kind.empty() ? "confidence" : d.confidence_kind)), d.stamp,
                  p_.camera_frame, d.confidence->width(), d.confidence->height(), d.confidence->data());
  }

  void write_tick(Io& io) {
    // Map clouds, paths and the mesh carry the newest stamp seen: tick time, or the source's
    // time when the packets carry it (a bag source with stamps: bag).
    last_stamp_ = std::max(last_stamp_, io.time());
    for (const Message* m : {static_cast<const Message*>(kDepth(io).get()), static_cast<const Message*>(kRgb(io).get()),
                             static_cast<const Message*>(kCameraPose(io).get()), static_cast<const Message*>(kVehicle(io).get())})
      if (m) last_stamp_ = std::max(last_stamp_, m->stamp);
    const auto info = kInfo(io);
    if (const auto d = kDepth(io); d && kDepth.fresh(io)) {
      write_depth("/camera/depth/image", *d);
      if (info) write_info("/camera/depth/camera_info", *info, d->stamp);
    }
    if (const auto d = kCompleted(io); d && kCompleted.fresh(io)) {
      write_depth("/augplan/completed_depth", *d);
      if (info) write_info("/augplan/completed_depth/camera_info", *info, d->stamp);
    }
    if (const auto c = kRgb(io); c && kRgb.fresh(io))
      bag_->colour(topic("/camera/rgb/image_color"), c->stamp, p_.camera_frame, c->image.width(), c->image.height(),
                   c->image.data());
    std::vector<StampedTransform> tf;
    if (const auto v = kVehicle(io); v && kVehicle.fresh(io)) {
      tf.push_back({v->stamp, p_.world_frame, p_.vehicle_frame, v->T_parent_child});
      vehicle_path_.push_back({v->stamp, p_.world_frame, p_.vehicle_frame, v->T_parent_child});
    }
    if (const auto c = kCameraPose(io); c && kCameraPose.fresh(io)) {
      tf.push_back({c->stamp, p_.world_frame, p_.camera_frame, c->T_parent_child});
      camera_path_.push_back({c->stamp, p_.world_frame, p_.camera_frame, c->T_parent_child});
    }
    if (!tf.empty()) bag_->tf(topic("/tf"), tf.front().stamp, tf);
    if (const auto c = kCloud(io); c && kCloud.fresh(io)) {
      std::vector<Eigen::Vector3f> pts;  // world frame, so the cloud needs no tf of its sensor
      pts.reserve(c->points.size());
      const Eigen::Isometry3f T = c->T_world_sensor.cast<float>();
      for (const auto& p : c->points) pts.push_back(T * p);
      bag_->cloud(topic("/augplan/cloud"), c->stamp, p_.world_frame, pts);
    }
    if (const auto m = kMap(io)) {
      map_ = m;
      if (p_.map_period > 0 && io.time() >= next_map_ - 1e-9) {
        write_map(*m, last_stamp_);
        next_map_ = io.time() + p_.map_period;
      }
    }
    if (p_.path_period > 0 && io.time() >= next_path_ - 1e-9) {
      if (!camera_path_.empty()) bag_->path(topic("/augplan/camera_path"), last_stamp_, p_.world_frame, camera_path_);
      if (!vehicle_path_.empty()) bag_->path(topic("/augplan/vehicle_path"), last_stamp_, p_.world_frame, vehicle_path_);
      next_path_ = io.time() + p_.path_period;
    }
  }

  void write_info(const std::string& name, const CameraInfo& info, double stamp) {
    CameraIntrinsics c;
    c.stamp = stamp;
    c.frame_id = p_.camera_frame;
    c.width = info.width, c.height = info.height;
    c.fx = info.fx, c.fy = info.fy, c.cx = info.cx, c.cy = info.cy;
    bag_->camera_info(topic(name), c);
  }

  void write_mesh(const std::string& file) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) {
      ctx_.log().warn("mesh_ply {} does not exist at the end of the run; no /augplan/mesh", file);
      return;
    }
    bag_->mesh_marker(topic("/augplan/mesh"), last_stamp_, p_.world_frame, read_ply_triangles(file));
  }

  void write_map(const MapHandle& h, double stamp) {
    if (!h.map) return;
    const MapClouds clouds = export_map(*h.map, p_.esdf ? p_.esdf_max_distance : -1.0);
    bag_->cloud(topic("/augplan/map/occupied"), stamp, p_.world_frame, clouds.occupied);
    if (p_.esdf) bag_->cloud(topic("/augplan/map/esdf"), stamp, p_.world_frame, clouds.esdf_points, "distance", clouds.esdf_values);
  }

  StageContext& ctx_;
  const RosbagWriterParams p_;
  std::unique_ptr<BagWriter> bag_;
  std::vector<StampedTransform> camera_path_, vehicle_path_;
  std::shared_ptr<const MapHandle> map_;
  double last_stamp_ = 0.0, next_map_ = 0.0, next_path_ = 0.0;
};

}  // namespace

StageSpec rosbag_writer_spec() {
  StageSpec s = StageSpec::of<RosbagWriter>(
      "io.rosbag_writer",
      "Records a run as a ROS 1 bag for RViz / Foxglove: depth and completed depth as 32FC1 sensor_msgs/Image "
      "(with their confidence or Laplace scale as a second 32FC1 image), colour as rgb8, CameraInfo, the camera "
      "and vehicle poses as /tf and nav_msgs/Path, point clouds (world frame) and the map (occupied voxel "
      "centres; ESDF values as field 'distance') as sensor_msgs/PointCloud2. Every message carries the stamp "
      "of the packet it records (simulated or source time). The bag is renamed into place at the end.");
  s.inputs = {kDepth.optional("depth (metres) -> /camera/depth/image"),
              kCompleted.optional("completed depth -> /augplan/completed_depth"),
              kRgb.optional("colour (B, G, R) -> /camera/rgb/image_color"),
              kInfo.latched("intrinsics, written with every depth image", false),
              kCameraPose.optional("T_world_camera -> /tf world -> camera_frame, /augplan/camera_path"),
              kVehicle.optional("T_world_body -> /tf world -> vehicle_frame, /augplan/vehicle_path"),
              kCloud.optional("points (sensor frame + pose) -> /augplan/cloud in the world frame"),
              kMap.latched("map -> /augplan/map/occupied and /augplan/map/esdf", false)};
  add_params(s, rosbag_writer_params());
  return s;
}

}  // namespace augplan::rosbag
