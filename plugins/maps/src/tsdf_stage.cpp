// augplan maps — map.tsdf: fuses depth images / point clouds into the TSDF, maintains the ESDF
// and publishes an immutable MapHandle per frame.
#include <spdlog/spdlog.h>

#include <chrono>

#include "augplan/maps/map_io.hpp"
#include "augplan/maps/tsdf_esdf_mapper.hpp"
#include "augplan/messages.hpp"
#include "augplan/resource_cache.hpp"
#include "map_stages.hpp"

namespace augplan::maps {
namespace {

MapperConfig config_from(const Params& p) {
  MapperConfig c;
  c.voxel_size = p.real("voxel_size");
  c.truncation = p.real("truncation") > 0 ? p.real("truncation") : 3.0 * c.voxel_size;
  c.min_ray_length = p.real("min_ray_length");
  c.max_ray_length = p.real("max_ray_length");
  c.max_weight = p.real("max_weight");
  c.weight_floor = p.real("weight_floor");
  c.use_weight_dropoff = p.boolean("use_weight_dropoff");
  c.carving = p.boolean("carving");
  c.clearing_distance = p.real("clearing_distance");
  c.clear_invalid = p.boolean("clear_invalid");
  c.confidence_mode = p.str("confidence_mode") == "ignore" ? ConfidenceMode::Ignore : ConfidenceMode::ScaleWeight;
  c.confidence_b0 = p.real("confidence_b0");
  c.confidence_free_space = p.boolean("confidence_free_space");
  c.esdf_max_distance = p.real("esdf_max_distance");
  c.esdf_min_distance = p.real("esdf_min_distance");
  c.esdf_min_diff = p.real("esdf_min_diff");
  c.min_weight = p.real("min_weight");
  c.occupied_sphere_radius = p.real("occupied_sphere_radius");
  c.clear_sphere_radius = p.real("clear_sphere_radius");
  return c;
}

void check_config(const Params& p) {
  try {
    config_from(p).validate();
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    const std::string key = msg.substr(0, msg.find(':'));
    throw ParamError(p.has(key) ? key : "voxel_size", msg);
  }
}

class TsdfStage final : public Stage {
 public:
  explicit TsdfStage(StageContext& ctx)
      : ctx_(ctx), mapper_(config_from(ctx.params())), esdf_every_(ctx.params().integer("update_esdf_every")) {
    const Params& p = ctx.params();
    if (p.has("save")) save_ = p.str("save");
    if (p.has("mesh_file")) mesh_ = p.str("mesh_file");
    if (p.has("slice_png")) slice_ = p.str("slice_png");
    slice_height_ = p.real("slice_height");
  }

  void process(Io& io) override {
    auto depth = io.input<DepthImage>("depth");
    auto cloud = io.input<PointCloud>("cloud");
    auto pose = io.input<Pose>("pose");
    auto info = io.input<CameraInfo>("info");
    std::optional<Eigen::Vector3d> robot;
    IntegrationStats ist;
    bool integrated = false;
    if (depth && io.fresh("depth")) {
      if (!pose || !io.fresh("pose") || !info) {
        if (!warned_++) ctx_.log().warn("depth frame without a pose of the same tick or camera info: skipped");
      } else {
        integrate_depth(*depth, *info, *pose, io.input<RgbImage>("rgb"), ist);
        robot = pose->T_world_body.translation();
        trajectory_.push_back(*robot);
        integrated = true;
      }
    }
    if (cloud && io.fresh("cloud")) {
      const IntegrationStats s = mapper_.integrate_points(cloud->points, cloud->colors, cloud->T_world_sensor);
      ist.ms += s.ms;
      ist.blocks_allocated += s.blocks_allocated;
      ist.blocks_in_band += s.blocks_in_band;
      ist.voxels_updated += s.voxels_updated;
      if (!robot) {
        robot = cloud->T_world_sensor.translation();
        trajectory_.push_back(*robot);
      }
      integrated = true;
    }
    if (!integrated) return;
    EsdfStats est;
    if (++frames_ % esdf_every_ == 0) est = mapper_.update_esdf(robot);
    const auto t0 = std::chrono::steady_clock::now();
    auto handle = io.make<MapHandle>();
    last_ = mapper_.snapshot();
    handle->map = last_;
    const double snap_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    io.emit<MapHandle>("map", std::move(handle));
    auto m = io.make<Metrics>();
    m->set("integration_ms", ist.ms)
        .set("esdf_ms", est.ms)
        .set("snapshot_ms", snap_ms)
        .set("blocks", static_cast<double>(mapper_.tsdf_block_count()))
        .set("blocks_allocated", static_cast<double>(ist.blocks_allocated))
        .set("voxels_observed", static_cast<double>(ist.voxels_updated))
        .set("esdf_voxels_changed", static_cast<double>(est.voxels_changed));
    io.emit<Metrics>("metrics", std::move(m));
  }

  void finish() override {
    if (!last_) {
      if (save_ || mesh_ || slice_) ctx_.log().warn("no frame was integrated; map files not written");
      return;
    }
    if (frames_ % esdf_every_ != 0) {
      mapper_.update_esdf(trajectory_.empty() ? std::nullopt : std::optional(trajectory_.back()));
      last_ = mapper_.snapshot();
    }
    if (save_) save_map(*last_, *save_);
    if (mesh_) write_ply(extract_mesh(*last_), *mesh_);
    if (slice_) {
      SliceOptions o;
      o.height = slice_height_;
      o.trajectories.push_back(trajectory_);
      write_slice_png(*last_, o, *slice_);
    }
  }

 private:
  void integrate_depth(const DepthImage& d, const CameraInfo& info, const Pose& pose,
                       const std::shared_ptr<const RgbImage>& rgb, IntegrationStats& st) {
    if (info.width != d.depth.width() || info.height != d.depth.height())
      throw std::runtime_error("map.tsdf: depth image is " + std::to_string(d.depth.width()) + "x" +
                               std::to_string(d.depth.height()) + " but camera info says " +
                               std::to_string(info.width) + "x" + std::to_string(info.height));
    DepthFrame f;
    f.depth = d.depth.data();
    f.width = d.depth.width();
    f.height = d.depth.height();
    f.fx = info.fx, f.fy = info.fy, f.cx = info.cx, f.cy = info.cy;
    f.T_world_camera = pose.T_world_body;
    if (rgb && rgb->image.width() == d.depth.width() && rgb->image.height() == d.depth.height() && rgb->image.channels() == 3) f.bgr = rgb->image.data();
    if (d.confidence && d.confidence->same_size(d.depth)) {
      f.confidence = d.confidence->data();
      if (d.confidence_kind == "laplace_scale") f.confidence_kind = DepthFrame::ConfidenceKind::LaplaceScale;
      else if (d.confidence_kind == "weight") f.confidence_kind = DepthFrame::ConfidenceKind::Weight;
      else if (!warned_conf_++) ctx_.log().warn("unknown confidence_kind '{}': confidence ignored", d.confidence_kind);
    }
    st = mapper_.integrate_depth(f);
  }

  StageContext& ctx_;
  TsdfEsdfMapper mapper_;
  std::int64_t esdf_every_;
  std::int64_t frames_ = 0;
  std::optional<std::string> save_, mesh_, slice_;
  double slice_height_ = 1.0;
  std::vector<Eigen::Vector3d> trajectory_;
  std::shared_ptr<const MapSnapshot> last_;
  int warned_ = 0, warned_conf_ = 0;
};

// The file's map, loaded once per process and file version (validation, then every episode).
std::shared_ptr<const MapSnapshot> cached_map(const Params& p) {
  try {
    return ResourceCache::process().shared<MapSnapshot>("map.load", resource_key(p), [&] { return load_map(p.str("file")); });
  } catch (const MapFileError& e) {
    throw ParamError("file", e.what());
  }
}

class LoadStage final : public Stage {
 public:
  explicit LoadStage(StageContext& ctx) : map_(cached_map(ctx.params())) {}
  void process(Io& io) override {
    if (emitted_) {
      io.end_of_stream();
      return;
    }
    auto h = io.make<MapHandle>();
    h->map = map_;
    io.emit<MapHandle>("map", std::move(h));
    emitted_ = true;
  }

 private:
  std::shared_ptr<const MapSnapshot> map_;
  bool emitted_ = false;
};

}  // namespace

StageSpec tsdf_stage_spec() {
  auto opt_out = [](const char* name, const char* doc) {
    return ParamSpec::required(name, ParamType::OutputPath).make_optional().describe(doc);
  };
  return StageSpec::of<TsdfStage>(
             "map.tsdf",
             "Voxblox-style block-hashed TSDF (projective integration of depth images, ray-cast lidar "
             "points) with an incremental ESDF; emits an immutable MapHandle snapshot after every frame.")
      .optional_input<DepthImage>("depth", "z-depth image (m, 0 = invalid), optional per-pixel confidence")
      .latched_input<CameraInfo>("info", "pinhole intrinsics of the depth image", false)
      .optional_input<Pose>("pose", "T_world_camera (optical frame) of the depth image, same tick")
      .optional_input<RgbImage>("rgb", "colour image registered to the depth (same size), for mesh colour")
      .optional_input<PointCloud>("cloud", "lidar / point cloud, ray cast per point from its sensor origin")
      .output<MapHandle>("map", "TSDF + ESDF snapshot (backend \"tsdf\")")
      .output<Metrics>("metrics", "integration_ms, esdf_ms, snapshot_ms, blocks, voxels_observed")
      .param(ParamSpec::real("voxel_size", 0.10).range(0.005, 5.0).in("m").describe("voxel edge length"))
      .param(ParamSpec::real("truncation", 0.0).at_least(0.0).in("m").describe("truncation distance; 0 = 3 voxels"))
      .param(ParamSpec::real("min_ray_length", 0.1).at_least(0.0).in("m").describe("shorter returns are ignored"))
      .param(ParamSpec::real("max_ray_length", 5.0).at_least(0.0).in("m").describe("longer returns do not add surface"))
      .param(ParamSpec::real("max_weight", 1e4).at_least(1e-6).describe("cap of the accumulated TSDF weight"))
      .param(ParamSpec::real("weight_floor", 1e-3).at_least(0.0).describe("minimum of the 1/z^2 measurement weight"))
      .param(ParamSpec::boolean("use_weight_dropoff", true).describe("linear weight drop-off behind the surface (voxblox)"))
      .param(ParamSpec::boolean("carving", true).describe("update free space between sensor and surface"))
      .param(ParamSpec::real("clearing_distance", 0.0).at_least(0.0).in("m")
                 .describe("> 0: returns beyond max_ray_length carve free space up to this range (0 = off)"))
      .param(ParamSpec::boolean("clear_invalid", false)
                 .describe("invalid (0) pixels also carve free space up to clearing_distance (0 can mean too close)"))
      .param(ParamSpec::string("confidence_mode", "scale_weight").one_of({"ignore", "scale_weight"})
                 .describe("use DepthImage::confidence: laplace_scale b -> w *= 1/(1+(b/b0)^2); weight c -> w *= c"))
      .param(ParamSpec::real("confidence_b0", 0.05).at_least(1e-6).in("m").describe("Laplace scale that halves the weight"))
      .param(ParamSpec::boolean("confidence_free_space", true)
                 .describe("laplace_scale on carving updates in front of the band: w *= max(1/(1+(b/b0)^2), "
                           "1 - exp(-margin/b)/2), the probability that the surface lies beyond the band"))
      .param(ParamSpec::real("esdf_max_distance", 2.0).at_least(0.0).in("m").describe("ESDF saturation distance"))
      .param(ParamSpec::real("esdf_min_distance", 0.0).at_least(0.0).in("m")
                 .describe("fixed band |tsdf| < this takes the TSDF value; 0 = truncation"))
      .param(ParamSpec::real("esdf_min_diff", 1e-3).at_least(0.0).in("m").describe("ignore smaller TSDF changes in the ESDF"))
      .param(ParamSpec::real("min_weight", 1e-4).at_least(1e-9).describe("TSDF weight from which a voxel counts as observed"))
      .param(ParamSpec::real("occupied_sphere_radius", 3.0).at_least(0.0).in("m")
                 .describe("unknown voxels within this distance of the robot become obstacles (0 = off)"))
      .param(ParamSpec::real("clear_sphere_radius", 0.0).at_least(0.0).in("m")
                 .describe("unknown voxels within this distance of the robot become free (0 = off, as the paper)"))
      .param(ParamSpec::integer("update_esdf_every", 1).range(1, 1000000).describe("update the ESDF every N integrated frames"))
      .param(opt_out("save", "map file written at the end (atomically)"))
      .param(opt_out("mesh_file", "PLY mesh written at the end"))
      .param(opt_out("slice_png", "horizontal ESDF slice with the trajectory, written at the end"))
      .param(ParamSpec::real("slice_height", 1.0).in("m").describe("world z of slice_png"))
      .checked_by([](const Params& p, PortTypes&) { check_config(p); });
}

StageSpec load_stage_spec() {
  return StageSpec::of<LoadStage>("map.load", "Loads a map file written by map.tsdf (save) and emits it once.")
      .output<MapHandle>("map", "the loaded TSDF + ESDF map")
      .param(ParamSpec::path("file").describe("map file (.apmap)"))
      .checked_by([](const Params& p, PortTypes&) {
        // The structure only (maps are large), once per file version and process: a sweep
        // validates every grid point.
        try {
          (void)ResourceCache::process().shared<bool>("map.load.check", resource_key(p), [&] {
            check_map_file(p.str("file"));
            return std::make_shared<const bool>(true);
          });
        } catch (const MapFileError& e) {
          throw ParamError("file", e.what());
        }
      });
}

}  // namespace augplan::maps
