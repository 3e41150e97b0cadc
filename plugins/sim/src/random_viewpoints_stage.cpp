// sim.random_viewpoints — random camera poses in the free space of a world, for training data.
//
// It is a source that builds its own world (same params as sim.indoor_world) and also emits
// it: the runtime ends a run when all input-less stages have ended, and sim.indoor_world ends
// at tick 0, so a stage fed only by a latched world could not keep the run alive.
#include <cmath>
#include <filesystem>

#include <spdlog/logger.h>

#include "augplan/messages.hpp"
#include "augplan/sim/layout.hpp"
#include "augplan/sim/mesh_io.hpp"
#include "augplan/sim/sim_world.hpp"
#include "sim_stages.hpp"
#include "world_source.hpp"

namespace augplan::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct ViewParams {
  std::int64_t count = 30;
  double clearance = 0.3, z_lo = 0.3, z_hi = 2.2, pitch_lo = -20 * kDeg, pitch_hi = 35 * kDeg;
  double min_view_distance = 0.6;
  std::int64_t max_attempts = 20000;
};

ViewParams view_params(const Params& p) {
  ViewParams v;
  v.count = p.integer("count");
  v.clearance = p.real("clearance");
  const auto& h = p.get<std::vector<double>>("height");
  const auto& pr = p.get<std::vector<double>>("pitch");
  if (!(h[0] < h[1])) throw ParamError("height", "expected [z_min, z_max] with z_min < z_max (m)");
  if (!(pr[0] <= pr[1]) || pr[0] < -89 || pr[1] > 89)
    throw ParamError("pitch", "expected [min, max] in degrees with -89 <= min <= max <= 89");
  v.z_lo = h[0];
  v.z_hi = h[1];
  v.pitch_lo = pr[0] * kDeg;
  v.pitch_hi = pr[1] * kDeg;
  v.min_view_distance = p.real("min_view_distance");
  v.max_attempts = p.integer("max_attempts");
  return v;
}

class RandomViewpoints final : public Stage {
 public:
  explicit RandomViewpoints(StageContext& ctx)
      : ctx_(ctx), v_(view_params(ctx.params())),
        world_(std::make_shared<const SimWorld>(world_scene_from(ctx.params()))) {}

  void process(Io& io) override {
    if (io.tick() == 0) {
      auto w = io.make<WorldHandle>();
      w->world = world_;
      io.emit<WorldHandle>("world", std::move(w));
    }
    auto pose = io.make<Pose>();
    pose->T_world_body = sample();
    pose->child_frame_id = "camera";
    io.emit<Pose>("pose", std::move(pose));
    if (++emitted_ >= v_.count) io.end_of_stream();
  }

 private:
  /// Rejection sampling: a position uniform in the world's bounds (z in the height range) with
  /// signed distance > clearance, a uniform yaw and pitch, kept when the optical axis sees a
  /// surface no closer than min_view_distance (no views pressed against a wall).
  Eigen::Isometry3d sample() {
    const auto b = world_->bounds();
    const double z_lo = std::max(v_.z_lo, b.min().z()), z_hi = std::min(v_.z_hi, b.max().z());
    Rng& rng = ctx_.rng();
    for (std::int64_t k = 0; k < v_.max_attempts; ++k) {
      const Eigen::Vector3d p(rng.uniform(b.min().x(), b.max().x()), rng.uniform(b.min().y(), b.max().y()),
                              rng.uniform(z_lo, z_hi));
      const double yaw = rng.uniform(-M_PI, M_PI), pitch = rng.uniform(v_.pitch_lo, v_.pitch_hi);
      if (world_->signed_distance(p) <= v_.clearance) continue;
      // Body: yaw about z, then pitch about body y (positive: x forward tips down).
      const Eigen::Matrix3d R_wb =
          (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
              .toRotationMatrix();
      Eigen::Matrix3d R_bo;  // optical axes in the body frame: x = -y_b, y = -z_b, z = x_b
      R_bo << 0, 0, 1, -1, 0, 0, 0, -1, 0;
      const Eigen::Matrix3d R_wo = R_wb * R_bo;
      const auto hit = world_->raycast(p, R_wo.col(2), 1e3);
      if (!hit || hit->distance < v_.min_view_distance) continue;
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = R_wo;
      T.translation() = p;
      return T;
    }
    throw std::runtime_error("sim.random_viewpoints: no free viewpoint found in " +
                             std::to_string(v_.max_attempts) + " attempts (clearance " +
                             std::to_string(v_.clearance) + " m, height range); relax the params");
  }

  StageContext& ctx_;
  ViewParams v_;
  std::shared_ptr<const SimWorld> world_;
  std::int64_t emitted_ = 0;
};

}  // namespace

StageSpec random_viewpoints_spec() {
  StageSpec spec = StageSpec::of<RandomViewpoints>(
             "sim.random_viewpoints",
             "Source of random camera poses in free space (training data). Builds the world like "
             "sim.indoor_world (and emits it on 'world' at tick 0), then every tick a T_world_camera "
             "(optical frame) at a position uniform in the world bounds with z in 'height' and "
             "signed distance > clearance, yaw uniform, pitch uniform in 'pitch'; views whose optical "
             "axis hits a surface closer than min_view_distance are redrawn. Ends after 'count' poses.")
      .output<WorldHandle>("world", "the world (emitted once, at tick 0)")
      .output<Pose>("pose", "T_world_camera of the optical frame (x right, y down, z forward)");
  add_world_params(spec)
      .param(ParamSpec::integer("count", 30).at_least(1).describe("poses to emit, one per tick"))
      .param(ParamSpec::real("clearance", 0.3).at_least(0.0).in("m").describe("minimum distance to any surface"))
      .param(ParamSpec::reals("height", {0.3, 2.2}).with_length(2).in("m").describe("[min, max] world z of the camera"))
      .param(ParamSpec::reals("pitch", {-20, 35}).with_length(2).in("deg").describe("[min, max] pitch, positive looks down"))
      .param(ParamSpec::real("min_view_distance", 0.6).at_least(0.0).in("m").describe(
          "the optical axis must hit a surface at least this far away"))
      .param(ParamSpec::integer("max_attempts", 20000).at_least(1).describe("rejection-sampling attempts per pose"))
      .checked_by([](const Params& p, PortTypes&) {
        (void)view_params(p);
        (void)cached_world_scene(p);
      });
  return spec;
}

}  // namespace augplan::sim
