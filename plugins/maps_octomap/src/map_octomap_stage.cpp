// map.octomap — integrates depth images (or point clouds) into an OctoMap and emits snapshots.
#include <spdlog/spdlog.h>

#include <chrono>

#include "augplan/maps_octomap/depth_cloud.hpp"
#include "augplan/maps_octomap/octomap_io.hpp"
#include "augplan/maps_octomap/octomap_mapper.hpp"
#include "augplan/messages.hpp"
#include "octomap_stages.hpp"

namespace augplan::octo {
namespace {

std::optional<Eigen::AlignedBox3d> box_param(const Params& p, const std::string& key) {
  if (!p.has(key)) return std::nullopt;
  const auto& v = p.get<std::vector<double>>(key);
  const Eigen::AlignedBox3d b(Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Vector3d(v[3], v[4], v[5]));
  if (!(v[0] < v[3] && v[1] < v[4] && v[2] < v[5]))
    throw ParamError(key, "expected [xmin, ymin, zmin, xmax, ymax, zmax] with min < max on every axis");
  return b;
}

/// Mapper parameters from the stage parameters; throws ParamError naming the key.
OctomapParams mapper_params(const Params& p) {
  OctomapParams o;
  o.resolution = p.real("resolution");
  o.max_range = p.real("max_range");
  o.prob_hit = p.real("prob_hit");
  o.prob_miss = p.real("prob_miss");
  o.clamping_min = p.real("clamping_min");
  o.clamping_max = p.real("clamping_max");
  o.occupancy_threshold = p.real("occupancy_threshold");
  o.discretize = p.boolean("discretize");
  o.lazy_eval = p.boolean("lazy_eval");
  o.edt = p.boolean("edt");
  o.max_distance = p.real("max_distance");
  o.unknown_is_occupied = p.boolean("unknown_is_occupied");
  o.edt_box = box_param(p, "edt_bounds");
  o.edt_margin = p.real("edt_margin");
  o.edt_growth = p.real("edt_growth");
  o.clear_sphere_radius = p.real("clear_sphere_radius");
  if (!(o.prob_hit > 0.5)) throw ParamError("prob_hit", "must be above 0.5 (a hit must raise the occupancy)");
  if (!(o.prob_miss < 0.5)) throw ParamError("prob_miss", "must be below 0.5 (a miss must lower the occupancy)");
  if (!(o.clamping_min < o.occupancy_threshold))
    throw ParamError("clamping_min", "must be below occupancy_threshold (" + std::to_string(o.occupancy_threshold) + ")");
  if (!(o.clamping_max > o.occupancy_threshold))
    throw ParamError("clamping_max", "must be above occupancy_threshold (" + std::to_string(o.occupancy_threshold) + ")");
  try {
    o.validate();
  } catch (const std::invalid_argument& e) {
    throw ParamError("resolution", e.what());
  }
  return o;
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

class OctomapStage final : public Stage {
 public:
  explicit OctomapStage(StageContext& ctx)
      : ctx_(ctx), mapper_(mapper_params(ctx.params())), edt_every_(ctx.params().integer("edt_every")),
        snapshot_every_(ctx.params().integer("snapshot_every")),
        stride_(static_cast<int>(ctx.params().integer("pixel_stride"))) {}

  void process(Io& io) override {
    auto depth = io.input<DepthImage>("depth");
    auto cloud = io.input<PointCloud>("cloud");
    if (!depth && !cloud) return;  // woken by a pose alone
    IntegrationStats st;
    if (depth) {
      auto info = io.input<CameraInfo>("info");
      auto pose = io.input<Pose>("pose");
      if (!info || !pose) {
        if (skipped_++ < 5)
          ctx_.log().warn("tick {}: depth image without {} in the same tick, frame skipped", io.tick(),
                          info ? "a pose" : "camera info");
      } else {
        const auto pts = depth_to_world_points(depth->depth, *info, pose->T_world_body, stride_);
        st = mapper_.integrate_points(pts, pose->T_world_body.translation());
        mapper_.apply_clear_sphere(pose->T_world_body.translation());
      }
    }
    if (cloud) {
      const IntegrationStats c = mapper_.integrate_cloud(*cloud);
      st.insert_ms += c.insert_ms;
      st.points += c.points;
      if (!depth) mapper_.apply_clear_sphere(cloud->T_world_sensor.translation());
    }
    ++frames_;
    double edt_ms = 0.0, snap_ms = 0.0;
    if (mapper_.params().edt && frames_ % edt_every_ == 0) edt_ms = mapper_.update_edt();
    if (frames_ % snapshot_every_ == 0) {
      const auto t0 = std::chrono::steady_clock::now();
      edt_ms += mapper_.edt_stale() ? mapper_.update_edt() : 0.0;
      auto snap = mapper_.snapshot();
      snap_ms = ms_since(t0);
      auto msg = io.make<MapHandle>();
      msg->map = std::move(snap);
      io.emit<MapHandle>("map", std::move(msg));
    }
    auto m = io.make<Metrics>();
    m->set("insert_ms", st.insert_ms)
        .set("edt_ms", edt_ms)
        .set("snapshot_ms", snap_ms)
        .set("points", static_cast<double>(st.points))
        .set("nodes", static_cast<double>(mapper_.num_nodes()))
        .set("edt_rebuilds", mapper_.edt_rebuilds());
    io.emit<Metrics>("metrics", std::move(m));
  }

  void finish() override {
    const Params& p = ctx_.params();
    if (frames_ > 0) {
      if (p.has("save_bt")) save(p.str("save_bt"), OctomapFormat::Binary);
      if (p.has("save_ot")) save(p.str("save_ot"), OctomapFormat::Full);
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
  OctomapMapper mapper_;
  std::int64_t edt_every_, snapshot_every_;
  int stride_;
  std::int64_t frames_ = 0, skipped_ = 0;
};

}  // namespace

StageSpec map_octomap_spec() {
  return StageSpec::of<OctomapStage>(
             "map.octomap",
             "OctoMap occupancy octree (Hornung et al. 2013) built from z-depth images and/or point "
             "clouds with insertPointCloud, plus a DynamicEDT3D Euclidean distance field (Lau et al. "
             "2010). Emits an immutable MapHandle snapshot (backend 'octomap': a copy of the tree and "
             "of the distance grid) every snapshot_every frames, and per-frame timing metrics. Unknown "
             "space is Unknown and has no distance. Saves .bt/.ot files at the end when asked. "
             "See docs/octomap.md.")
      .optional_input<DepthImage>("depth", "z-depth image (m, 0 = invalid)")
      .latched_input<CameraInfo>("info", "pinhole intrinsics of the depth image", false)
      .optional_input<Pose>("pose", "T_world_camera (optical frame) of the depth image, same tick")
      .optional_input<PointCloud>("cloud", "points in the sensor frame with T_world_sensor (e.g. a lidar)")
      .output<MapHandle>("map", "immutable snapshot (MapQuery backend 'octomap')")
      .output<Metrics>("metrics", "insert_ms, edt_ms, snapshot_ms, points, nodes, edt_rebuilds per frame")
      .param(ParamSpec::real("resolution", 0.10).range(0.005, 10.0).in("m").describe("leaf voxel edge"))
      .param(ParamSpec::real("max_range", 5.0).range(0.0, 1000.0).in("m").describe(
          "rays longer than this clear space up to it and mark nothing occupied (0: unlimited)"))
      .param(ParamSpec::real("prob_hit", 0.7).range(0.5, 1.0).describe("occupancy probability of a hit (OctoMap default 0.7)"))
      .param(ParamSpec::real("prob_miss", 0.4).range(0.0, 0.5).describe("occupancy probability of a miss (OctoMap default 0.4)"))
      .param(ParamSpec::real("clamping_min", 0.1192).range(0.0, 1.0).describe("lower clamping threshold (OctoMap default 0.1192)"))
      .param(ParamSpec::real("clamping_max", 0.971).range(0.0, 1.0).describe("upper clamping threshold (OctoMap default 0.971)"))
      .param(ParamSpec::real("occupancy_threshold", 0.5).range(0.0, 1.0).describe("occupied when the probability exceeds this"))
      .param(ParamSpec::boolean("discretize", true).describe(
          "insertPointCloud 'discretize': one ray per endpoint voxel instead of per point (faster)"))
      .param(ParamSpec::boolean("lazy_eval", false).describe(
          "skip inner-node updates while inserting; they are brought up to date before EDT updates and snapshots"))
      .param(ParamSpec::integer("pixel_stride", 1).range(1, 64).describe("use every n-th depth row and column"))
      .param(ParamSpec::boolean("edt", true).describe("maintain the DynamicEDT3D distance field (distance() queries)"))
      .param(ParamSpec::real("max_distance", 2.0).range(1e-3, 100.0).in("m").describe("distance-field clamp"))
      .param(ParamSpec::boolean("unknown_is_occupied", true).describe(
          "distance field treats unknown voxels as obstacles (free-space distances never exceed the distance to unknown space)"))
      .param(ParamSpec::reals("edt_bounds", {}).make_optional().with_length(6).in("m").describe(
          "fixed distance-field box [xmin, ymin, zmin, xmax, ymax, zmax]; default: the observed bounds plus edt_margin, "
          "re-initialised when the map outgrows it"))
      .param(ParamSpec::real("edt_margin", 0.5).range(0.0, 100.0).in("m").describe("margin around the observed bounds (automatic box)"))
      .param(ParamSpec::real("edt_growth", 2.0).range(0.0, 100.0).in("m").describe(
          "automatic box: a face the map outgrew moves this far beyond the margin, so that re-initialisations "
          "of the distance field happen every few metres of new space, not every frame"))
      .param(ParamSpec::real("clear_sphere_radius", 0.0).range(0.0, 100.0).in("m").describe(
          "unknown voxels this close to the sensor are assumed free, sticky until observed (voxblox's clear sphere, "
          "as map.tsdf's parameter); state() reports them Free, observed_state() Unknown; not saved (0: off)"))
      .param(ParamSpec::integer("edt_every", 1).at_least(1).describe(
          "update the distance field every n-th frame (snapshots always bring it up to date)"))
      .param(ParamSpec::integer("snapshot_every", 1).at_least(1).describe(
          "emit a map snapshot (tree copy) every n-th frame"))
      .param(ParamSpec::output_path("save_bt", "").make_optional().describe(
          "write the final map as an OctoMap binary .bt file (max likelihood), relative to --output-dir"))
      .param(ParamSpec::output_path("save_ot", "").make_optional().describe(
          "write the final map as an OctoMap .ot file (full log-odds), relative to --output-dir"))
      .checked_by([](const Params& p, PortTypes& types) {
        mapper_params(p);
        const bool depth = types.inputs.count("depth") > 0, cloud = types.inputs.count("cloud") > 0;
        if (!depth && !cloud)
          throw std::invalid_argument("map.octomap needs 'depth' (with 'info' and 'pose') or 'cloud' connected");
        if (depth && (!types.inputs.count("info") || !types.inputs.count("pose")))
          throw std::invalid_argument("map.octomap: 'depth' needs 'info' and 'pose' connected as well");
      });
}

}  // namespace augplan::octo
