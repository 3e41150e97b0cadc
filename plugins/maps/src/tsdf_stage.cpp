// augplan maps — map.tsdf: fuses depth images / point clouds into the TSDF, maintains the ESDF
// and publishes an immutable MapHandle per frame.
#include <spdlog/spdlog.h>

#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>

#include "augplan/maps/map_io.hpp"
#include "augplan/maps/tsdf_esdf_mapper.hpp"
#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/resource_cache.hpp"
#include "map_stages.hpp"

namespace augplan::maps {
namespace {

constexpr Input<DepthImage> kDepth{"depth"};
constexpr Input<CameraInfo> kInfo{"info"};
constexpr Input<Pose> kPose{"pose"};
constexpr Input<RgbImage> kRgb{"rgb"};
constexpr Input<PointCloud> kCloud{"cloud"};
constexpr Output<MapHandle> kMap{"map"};  // map.tsdf and map.load
constexpr Output<Metrics> kMetrics{"metrics"};

/// map.tsdf's parameters: the mapper's options held whole (truncation 0 = 3 voxels) and the stage's.
struct TsdfParams {
  MapperConfig mapper = [] {
    MapperConfig c;
    c.truncation = 0.0;
    return c;
  }();
  std::int64_t update_esdf_every = 1;
  std::optional<std::string> save;
  std::optional<std::string> mesh_file;
  std::optional<std::string> slice_png;
  double slice_height = 1.0;

  MapperConfig mapper_config() const {
    MapperConfig c = mapper;
    if (!(c.truncation > 0)) c.truncation = 3.0 * c.voxel_size;
    return c;
  }

  /// MapperConfig::validate() names the field first ("field: message"); every field it checks
  /// is a parameter of the same name, so that name is the key.
  void validate() const {
    try {
      mapper_config().validate();
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      throw ParamError(msg.substr(0, msg.find(':')), msg);
    }
  }
};

const ParamSet<TsdfParams>& tsdf_params() {
  using P = TsdfParams;
  using M = MapperConfig;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("voxel_size", &P::mapper, &M::voxel_size).range(0.005, 5.0).in("m").describe("voxel edge length")
      .bind("truncation", &P::mapper, &M::truncation).at_least(0.0).in("m").describe("truncation distance; 0 = 3 voxels")
      .bind("min_ray_length", &P::mapper, &M::min_ray_length).at_least(0.0).in("m").describe("shorter returns are ignored")
      .bind("max_ray_length", &P::mapper, &M::max_ray_length).at_least(0.0).in("m").describe("longer returns do not add surface")
      .bind("max_weight", &P::mapper, &M::max_weight).at_least(1e-6).describe("cap of the accumulated TSDF weight")
      .bind("weight_floor", &P::mapper, &M::weight_floor).at_least(0.0).describe("minimum of the 1/z^2 measurement weight")
      .bind("use_weight_dropoff", &P::mapper, &M::use_weight_dropoff).describe("linear weight drop-off behind the surface (voxblox)")
      .bind("carving", &P::mapper, &M::carving).describe("update free space between sensor and surface")
      .bind("clearing_distance", &P::mapper, &M::clearing_distance).at_least(0.0).in("m")
      .describe("> 0: returns beyond max_ray_length carve free space up to this range (0 = off)")
      .bind("clear_invalid", &P::mapper, &M::clear_invalid)
      .describe("invalid (0) pixels also carve free space up to clearing_distance (0 can mean too close)")
      .bind_choice("confidence_mode", {{"ignore", ConfidenceMode::Ignore}, {"scale_weight", ConfidenceMode::ScaleWeight}},
                   &P::mapper, &M::confidence_mode)
      .describe("use DepthImage::confidence: laplace_scale b -> w *= 1/(1+(b/b0)^2); weight c -> w *= c")
      .bind("confidence_b0", &P::mapper, &M::confidence_b0).at_least(1e-6).in("m").describe("Laplace scale that halves the weight")
      .bind("confidence_free_space", &P::mapper, &M::confidence_free_space)
      .describe("laplace_scale on carving updates in front of the band: w *= max(1/(1+(b/b0)^2), "
                "1 - exp(-margin/b)/2), the probability that the surface lies beyond the band")
      .bind_choice("incidence_correction",
                   {{"off", IncidenceCorrection::Off}, {"both", IncidenceCorrection::Both},
                    {"free_side", IncidenceCorrection::FreeSide}},
                   &P::mapper, &M::incidence_correction)
      .describe("in-band distances times the cosine of the ray's incidence on the surface (normal from the depth "
                "image): distance to the tangent plane, not along an oblique ray; both sides of the surface, or "
                "only in front of it (free_side)")
      .bind("incidence_step", &P::mapper, &M::incidence_step).range(1, 16).describe("px, half-width of the normal's difference stencil")
      .bind("incidence_min_cosine", &P::mapper, &M::incidence_min_cosine).range(0.01, 1.0)
      .describe("lower clamp of the incidence cosine")
      .bind("esdf_max_distance", &P::mapper, &M::esdf_max_distance).at_least(0.0).in("m").describe("ESDF saturation distance")
      .bind("esdf_min_distance", &P::mapper, &M::esdf_min_distance).at_least(0.0).in("m")
      .describe("fixed band |tsdf| < this takes the TSDF value; 0 = truncation")
      .bind("esdf_min_diff", &P::mapper, &M::esdf_min_diff).at_least(0.0).in("m").describe("ignore smaller TSDF changes in the ESDF")
      .bind("esdf_uncertainty_scales", &P::mapper, &M::esdf_uncertainty_scales).at_least(0.0)
      .describe("k > 0: ESDF sources take tsdf - k b, b the voxel's averaged Laplace scale (laplace_scale depth only; 0 = off)")
      .bind("min_weight", &P::mapper, &M::min_weight).at_least(1e-9).describe("TSDF weight from which a voxel counts as observed")
      .bind("occupied_sphere_radius", &P::mapper, &M::occupied_sphere_radius).at_least(0.0).in("m")
      .describe("unknown voxels within this distance of the robot become obstacles (0 = off)")
      .bind("clear_sphere_radius", &P::mapper, &M::clear_sphere_radius).at_least(0.0).in("m")
      .describe("unknown voxels within this distance of the robot become free (0 = off, as the paper)")
      .bind("update_esdf_every", &P::update_esdf_every).range(1, 1000000).describe("update the ESDF every N integrated frames")
      .bind("save", &P::save).as_output_path().describe("map file written at the end (atomically)")
      .bind("mesh_file", &P::mesh_file).as_output_path().describe("PLY mesh written at the end")
      .bind("slice_png", &P::slice_png).as_output_path()
      .describe("horizontal ESDF slice with the trajectory, written at the end")
      .bind("slice_height", &P::slice_height).in("m").describe("world z of slice_png");
  return set;
}

struct MapLoadParams {
  std::string file;
};

const ParamSet<MapLoadParams>& map_load_params() {
  static const ParamSet<MapLoadParams> set =
      ParamSet<MapLoadParams>().bind("file", &MapLoadParams::file).as_path().describe("map file (.apmap)");
  return set;
}

class TsdfStage final : public Stage {
 public:
  explicit TsdfStage(StageContext& ctx)
      : ctx_(ctx), params_(tsdf_params().read(ctx.params())), mapper_(params_.mapper_config()) {}

  void process(Io& io) override {
    auto depth = kDepth(io);
    auto cloud = kCloud(io);
    auto pose = kPose(io);
    auto info = kInfo(io);
    std::optional<Eigen::Vector3d> robot;
    IntegrationStats ist;
    bool integrated = false;
    if (depth && kDepth.fresh(io)) {
      if (!pose || !kPose.fresh(io) || !info) {
        if (!warned_++) ctx_.log().warn("depth frame without a pose of the same tick or camera info: skipped");
      } else {
        integrate_depth(*depth, *info, *pose, kRgb(io), ist);
        robot = pose->T_parent_child.translation();
        trajectory_.push_back(*robot);
        integrated = true;
      }
    }
    if (cloud && kCloud.fresh(io)) {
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
    if (++frames_ % params_.update_esdf_every == 0) est = mapper_.update_esdf(robot);
    const auto t0 = std::chrono::steady_clock::now();
    auto handle = io.make<MapHandle>();
    last_ = mapper_.snapshot();
    handle->map = last_;
    const double snap_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    kMap.emit(io, std::move(handle));
    auto m = io.make<Metrics>();
    m->set("integration_ms", ist.ms)
        .set("esdf_ms", est.ms)
        .set("snapshot_ms", snap_ms)
        .set("blocks", static_cast<double>(mapper_.tsdf_block_count()))
        .set("blocks_allocated", static_cast<double>(ist.blocks_allocated))
        .set("voxels_observed", static_cast<double>(ist.voxels_updated))
        .set("esdf_voxels_changed", static_cast<double>(est.voxels_changed));
    kMetrics.emit(io, std::move(m));
  }

  void finish() override {
    if (!last_) {
      if (params_.save || params_.mesh_file || params_.slice_png)
        ctx_.log().warn("no frame was integrated; map files not written");
      return;
    }
    if (frames_ % params_.update_esdf_every != 0) {
      mapper_.update_esdf(trajectory_.empty() ? std::nullopt : std::optional(trajectory_.back()));
      last_ = mapper_.snapshot();
    }
    if (params_.save) save_map(*last_, *params_.save);
    if (params_.mesh_file) write_ply(extract_mesh(*last_), *params_.mesh_file);
    if (params_.slice_png) {
      SliceOptions o;
      o.height = params_.slice_height;
      o.trajectories.push_back(trajectory_);
      write_slice_png(*last_, o, *params_.slice_png);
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
    f.T_world_camera = pose.T_parent_child;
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
  TsdfParams params_;
  TsdfEsdfMapper mapper_;
  std::int64_t frames_ = 0;
  std::vector<Eigen::Vector3d> trajectory_;
  std::shared_ptr<const MapSnapshot> last_;
  int warned_ = 0, warned_conf_ = 0;
};

// The file's map, loaded once per process and file version (validation, then every episode).
std::shared_ptr<const MapSnapshot> cached_map(const Params& p) {
  const std::string file = map_load_params().read(p).file;
  try {
    return ResourceCache::process().shared<MapSnapshot>("map.load", resource_key(p), [&] { return load_map(file); });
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
    kMap.emit(io, std::move(h));
    emitted_ = true;
  }

 private:
  std::shared_ptr<const MapSnapshot> map_;
  bool emitted_ = false;
};

}  // namespace

StageSpec tsdf_stage_spec() {
  StageSpec s = StageSpec::of<TsdfStage>(
      "map.tsdf",
      "Voxblox-style block-hashed TSDF (projective integration of depth images, ray-cast lidar "
      "points) with an incremental ESDF; emits an immutable MapHandle snapshot after every frame.");
  s.inputs = {kDepth.optional("z-depth image (m, 0 = invalid), optional per-pixel confidence"),
              kInfo.latched("pinhole intrinsics of the depth image", false),
              kPose.optional("T_world_camera (optical frame) of the depth image, same tick"),
              kRgb.optional("colour image registered to the depth (same size), for mesh colour"),
              kCloud.optional("lidar / point cloud, ray cast per point from its sensor origin")};
  s.outputs = {kMap.declare("TSDF + ESDF snapshot (backend \"tsdf\")"),
               kMetrics.declare("integration_ms, esdf_ms, snapshot_ms, blocks, voxels_observed")};
  add_params(s, tsdf_params());
  return s;
}

StageSpec load_stage_spec() {
  StageSpec s = StageSpec::of<LoadStage>("map.load", "Loads a map file written by map.tsdf (save) and emits it once.");
  s.outputs = {kMap.declare("the loaded TSDF + ESDF map")};
  add_params(s, map_load_params());
  s.checked_by([](const Params& p, PortTypes&) {
    const std::string file = map_load_params().read(p).file;
    // The structure only (maps are large), once per file version and process: a sweep
    // validates every grid point.
    try {
      (void)ResourceCache::process().shared<bool>("map.load.check", resource_key(p), [&] {
        check_map_file(file);
        return std::make_shared<const bool>(true);
      });
    } catch (const MapFileError& e) {
      throw ParamError("file", e.what());
    }
  });
  return s;
}

}  // namespace augplan::maps
