// map.octomap — integrates depth images (or point clouds) into an OctoMap and emits snapshots.
#include <spdlog/spdlog.h>

#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "augplan/maps_octomap/depth_cloud.hpp"
#include "augplan/maps_octomap/octomap_io.hpp"
#include "augplan/maps_octomap/octomap_mapper.hpp"
#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "octomap_stages.hpp"

namespace augplan::maps_octomap {
namespace {

constexpr Input<DepthImage> kDepth{"depth"};
constexpr Input<CameraInfo> kInfo{"info"};
constexpr Input<Pose> kPose{"pose"};
constexpr Input<PointCloud> kCloud{"cloud"};
constexpr Output<MapHandle> kMap{"map"};
constexpr Output<Metrics> kMetrics{"metrics"};

/// map.octomap's parameters: the mapper's options held whole (edt_bounds as a list for its
/// edt_box) and the stage's own (pixel_stride, confidence, edt_every, snapshot_every, save_bt, save_ot).
struct OctomapStageParams {
  OctomapParams octomap;
  int pixel_stride = 1;
  enum class ConfidenceMode { Ignore, ScaleWeight };
  ConfidenceMode confidence_mode = ConfidenceMode::Ignore;  // default: insertPointCloud's plain hits
  double confidence_b0 = 0.05;
  std::optional<std::vector<double>> edt_bounds;  // [xmin, ymin, zmin, xmax, ymax, zmax]
  std::int64_t edt_every = 1;
  std::int64_t snapshot_every = 1;
  std::optional<std::string> save_bt;
  std::optional<std::string> save_ot;

  OctomapParams mapper() const {
    OctomapParams o = octomap;
    if (const auto& v = edt_bounds) {
      o.edt_box = Eigen::AlignedBox3d(Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]),
                                      Eigen::Vector3d((*v)[3], (*v)[4], (*v)[5]));
    }
    return o;
  }

  void validate() const {
    if (const auto& v = edt_bounds; v && !((*v)[0] < (*v)[3] && (*v)[1] < (*v)[4] && (*v)[2] < (*v)[5]))
      throw ParamError("edt_bounds", "expected [xmin, ymin, zmin, xmax, ymax, zmax] with min < max on every axis");
    const OctomapParams& o = octomap;
    if (!(o.prob_hit > 0.5)) throw ParamError("prob_hit", "must be above 0.5 (a hit must raise the occupancy)");
    if (!(o.prob_miss < 0.5)) throw ParamError("prob_miss", "must be below 0.5 (a miss must lower the occupancy)");
    if (!(o.clamping_min < o.occupancy_threshold))
      throw ParamError("clamping_min", "must be below occupancy_threshold (" + std::to_string(o.occupancy_threshold) + ")");
    if (!(o.clamping_max > o.occupancy_threshold))
      throw ParamError("clamping_max", "must be above occupancy_threshold (" + std::to_string(o.occupancy_threshold) + ")");
    if (o.occupied_sphere_radius > 0 && !o.edt)
      throw ParamError("occupied_sphere_radius", "needs edt: true (the occupied sphere lives in the distance field)");
    try {
      mapper().validate();
    } catch (const std::invalid_argument& e) {
      throw ParamError("resolution", e.what());
    }
  }
};

const ParamSet<OctomapStageParams>& octomap_stage_params() {
  using P = OctomapStageParams;
  using O = OctomapParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("resolution", &P::octomap, &O::resolution).range(0.005, 10.0).in("m").describe("leaf voxel edge")
      .bind("max_range", &P::octomap, &O::max_range).range(0.0, 1000.0).in("m")
      .describe("rays longer than this clear space up to it and mark nothing occupied (0: unlimited)")
      .bind("prob_hit", &P::octomap, &O::prob_hit).range(0.5, 1.0).describe("occupancy probability of a hit (OctoMap default 0.7)")
      .bind("prob_miss", &P::octomap, &O::prob_miss).range(0.0, 0.5).describe("occupancy probability of a miss (OctoMap default 0.4)")
      .bind("clamping_min", &P::octomap, &O::clamping_min).range(0.0, 1.0).describe("lower clamping threshold (OctoMap default 0.1192)")
      .bind("clamping_max", &P::octomap, &O::clamping_max).range(0.0, 1.0).describe("upper clamping threshold (OctoMap default 0.971)")
      .bind("occupancy_threshold", &P::octomap, &O::occupancy_threshold).range(0.0, 1.0)
      .describe("occupied when the probability exceeds this")
      .bind("discretize", &P::octomap, &O::discretize)
      .describe("insertPointCloud 'discretize': one ray per endpoint voxel instead of per point (faster)")
      .bind("lazy_eval", &P::octomap, &O::lazy_eval)
      .describe("skip inner-node updates while inserting; they are brought up to date before EDT updates and snapshots")
      .bind("pixel_stride", &P::pixel_stride).range(1, 64).describe("use every n-th depth row and column")
      .bind_choice("confidence_mode", &P::confidence_mode,
                   {{"ignore", P::ConfidenceMode::Ignore}, {"scale_weight", P::ConfidenceMode::ScaleWeight}})
      .describe("scale_weight: weigh each hit by DepthImage::confidence as map.tsdf weighs its surface updates "
                "(laplace_scale b: 1/(1+(b/b0)^2); weight c: c); misses count in full; ignore: OctoMap's plain hits")
      .bind("confidence_b0", &P::confidence_b0).at_least(1e-6).in("m").describe("Laplace scale that halves a hit's weight")
      .bind("edt", &P::octomap, &O::edt).describe("maintain the distance field (distance() queries; incremental, chunked)")
      .bind("max_distance", &P::octomap, &O::max_distance).range(1e-3, 100.0).in("m").describe("distance-field clamp")
      .bind("unknown_is_occupied", &P::octomap, &O::unknown_is_occupied)
      .describe("distance field treats unknown voxels as obstacles (free-space distances never exceed the distance "
                "to unknown space)")
      .bind("distance_through_unknown", &P::octomap, &O::distance_through_unknown)
      .describe("distance waves cross unknown voxels that are not obstacles (the exact transform of the whole grid); "
                "false: unknown voxels hold no distance and distances travel along known voxels only, as map.tsdf's "
                "ESDF (fewer voxels to update)")
      .bind("edt_bounds", &P::edt_bounds).with_length(6).in("m")
      .describe("answer distances only inside this box [xmin, ymin, zmin, xmax, ymax, zmax]; default: wherever "
                "observed")
      .bind("clear_sphere_radius", &P::octomap, &O::clear_sphere_radius).range(0.0, 100.0).in("m")
      .describe("unknown voxels this close to the sensor are assumed free, sticky until observed (voxblox's clear sphere, "
                "as map.tsdf's parameter); state() reports them Free, observed_state() Unknown; not saved (0: off)")
      .bind("occupied_sphere_radius", &P::octomap, &O::occupied_sphere_radius).range(0.0, 100.0).in("m")
      .describe("unknown voxels this close to the sensor are obstacles for state() and the distance field, sticky until "
                "observed (map.tsdf's parameter, voxblox's planning map); observed_state() reports them Unknown; needs "
                "edt (0: off)")
      .bind("edt_every", &P::edt_every).at_least(1)
      .describe("update the distance field every n-th frame (snapshots always bring it up to date)")
      .bind("snapshot_every", &P::snapshot_every).at_least(1).describe("emit a map snapshot (tree copy) every n-th frame")
      .bind("save_bt", &P::save_bt).as_output_path()
      .describe("write the final map as an OctoMap binary .bt file (max likelihood), relative to --output-dir")
      .bind("save_ot", &P::save_ot).as_output_path()
      .describe("write the final map as an OctoMap .ot file (full log-odds), relative to --output-dir");
  return set;
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

class OctomapStage final : public Stage {
 public:
  explicit OctomapStage(StageContext& ctx)
      : ctx_(ctx), params_(octomap_stage_params().read(ctx.params())), mapper_(params_.mapper()) {}

  void process(Io& io) override {
    auto depth = kDepth(io);
    auto cloud = kCloud(io);
    if (!depth && !cloud) return;  // woken by a pose alone
    IntegrationStats st;
    if (depth) {
      auto info = kInfo(io);
      auto pose = kPose(io);
      if (!info || !pose) {
        if (skipped_++ < 5)
          ctx_.log().warn("tick {}: depth image without {} in the same tick, frame skipped", io.tick(),
                          info ? "a pose" : "camera info");
      } else {
        const auto pts = depth_to_world_points(depth->depth, *info, pose->T_parent_child, params_.pixel_stride);
        std::vector<float> weights;
        if (params_.confidence_mode == OctomapStageParams::ConfidenceMode::ScaleWeight && depth->confidence)
          weights = depth_hit_weights(depth->depth, *depth->confidence, depth->confidence_kind, params_.confidence_b0,
                                      params_.pixel_stride);
        st = mapper_.integrate_points(pts, pose->T_parent_child.translation(), weights.empty() ? nullptr : &weights);
        mapper_.apply_clear_sphere(pose->T_parent_child.translation());
        mapper_.apply_occupied_sphere(pose->T_parent_child.translation());
      }
    }
    if (cloud) {
      const IntegrationStats c = mapper_.integrate_cloud(*cloud);
      st.insert_ms += c.insert_ms;
      st.points += c.points;
      if (!depth) {
        mapper_.apply_clear_sphere(cloud->T_world_sensor.translation());
        mapper_.apply_occupied_sphere(cloud->T_world_sensor.translation());
      }
    }
    ++frames_;
    double edt_ms = 0.0, snap_ms = 0.0;
    if (mapper_.params().edt && frames_ % params_.edt_every == 0) edt_ms = mapper_.update_edt();
    if (frames_ % params_.snapshot_every == 0) {
      const auto t0 = std::chrono::steady_clock::now();
      edt_ms += mapper_.edt_stale() ? mapper_.update_edt() : 0.0;
      auto snap = mapper_.snapshot();
      snap_ms = ms_since(t0);
      auto msg = io.make<MapHandle>();
      msg->map = std::move(snap);
      kMap.emit(io, std::move(msg));
    }
    auto m = io.make<Metrics>();
    m->set("insert_ms", st.insert_ms)
        .set("edt_ms", edt_ms)
        .set("snapshot_ms", snap_ms)
        .set("points", static_cast<double>(st.points))
        .set("nodes", static_cast<double>(mapper_.num_nodes()));
    kMetrics.emit(io, std::move(m));
  }

  void finish() override {
    if (frames_ > 0) {
      if (params_.save_bt) save(*params_.save_bt, OctomapFormat::Binary);
      if (params_.save_ot) save(*params_.save_ot, OctomapFormat::Full);
    }
    Metrics m;
    m.set("frames", static_cast<double>(frames_))
        .set("frames_skipped", static_cast<double>(skipped_))
        .set("nodes", static_cast<double>(mapper_.num_nodes()))
        .set("memory_mb", mapper_.memory_mb())
        .label("backend", "octomap");
    ctx_.report(m);
  }

 private:
  void save(const std::string& path, OctomapFormat f) {
    save_octomap(*mapper_.observed_tree(), path, f);  // without the assumed-free voxels
    ctx_.log().info("wrote {} ({} nodes)", path, mapper_.num_nodes());
  }

  StageContext& ctx_;
  OctomapStageParams params_;
  OctomapMapper mapper_;
  std::int64_t frames_ = 0, skipped_ = 0;
};

}  // namespace

StageSpec map_octomap_spec() {
  StageSpec s = StageSpec::of<OctomapStage>(
      "map.octomap",
      "OctoMap occupancy octree (Hornung et al. 2013) built from z-depth images and/or point "
      "clouds with insertPointCloud, plus an incremental Euclidean distance field over 8^3-voxel "
      "chunks (Lau et al.'s dynamic brushfire, as DynamicEDT3D, fed by the tree's change detection). "
      "Emits an immutable MapHandle snapshot (backend 'octomap': a copy of the tree and a "
      "copy-on-write view of the distance field) every snapshot_every frames, and per-frame timing metrics. Unknown "
      "space is Unknown and has no distance. Saves .bt/.ot files at the end when asked. "
      "See docs/octomap.md.");
  s.inputs = {kDepth.optional("z-depth image (m, 0 = invalid)"),
              kInfo.latched("pinhole intrinsics of the depth image", false),
              kPose.optional("T_world_camera (optical frame) of the depth image, same tick"),
              kCloud.optional("points in the sensor frame with T_world_sensor (e.g. a lidar)")};
  s.outputs = {kMap.declare("immutable snapshot (MapQuery backend 'octomap')"),
               kMetrics.declare("insert_ms, edt_ms, snapshot_ms, points, nodes per frame")};
  add_params(s, octomap_stage_params());
  s.checked_by([](const Params&, PortTypes& types) {
    auto connected = [&](auto port) { return types.inputs.count(port.name()) > 0; };
    const bool depth = connected(kDepth), cloud = connected(kCloud);
    if (!depth && !cloud)
      throw std::invalid_argument("map.octomap needs 'depth' (with 'info' and 'pose') or 'cloud' connected");
    if (depth && (!connected(kInfo) || !connected(kPose)))
      throw std::invalid_argument("map.octomap: 'depth' needs 'info' and 'pose' connected as well");
  });
  return s;
}

}  // namespace augplan::maps_octomap
