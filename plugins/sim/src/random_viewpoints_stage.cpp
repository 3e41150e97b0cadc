// sim.random_viewpoints — random camera poses in the free space of a world, for training data.
//
// It is a source that builds its own world (same params as sim.indoor_world) and also emits
// it: the runtime ends a run when all input-less stages have ended, and sim.indoor_world ends
// at tick 0, so a stage fed only by a latched world could not keep the run alive.
#include <cmath>
#include <filesystem>

#include <spdlog/logger.h>

#include "augplan/messages.hpp"
#include "augplan/ports.hpp"
#include "augplan/resource_cache.hpp"
#include "augplan/sim/layout.hpp"
#include "augplan/sim/mesh_io.hpp"
#include "augplan/sim/sim_world.hpp"
#include "sim_stages.hpp"
#include "world_source.hpp"

namespace augplan::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

constexpr Output<WorldHandle> kWorld{"world"};
constexpr Output<Pose> kPose{"pose"};

struct RandomViewpointsParams {
  WorldParams world;
  std::int64_t count = 30;
  double clearance = 0.3;                    // m
  std::vector<double> height = {0.3, 2.2};   // m, [min, max] world z
  std::vector<double> pitch = {-20, 35};     // deg, [min, max]
  double min_view_distance = 0.6;            // m
  std::int64_t max_attempts = 20000;

  void validate() const {
    if (!(height[0] < height[1])) throw ParamError("height", "expected [z_min, z_max] with z_min < z_max (m)");
    if (!(pitch[0] <= pitch[1]) || pitch[0] < -89 || pitch[1] > 89)
      throw ParamError("pitch", "expected [min, max] in degrees with -89 <= min <= max <= 89");
  }
};

const ParamSet<RandomViewpointsParams>& random_viewpoints_params() {
  using P = RandomViewpointsParams;
  static const ParamSet<P> set = ParamSet<P>()
      .include(&P::world, world_params())
      .bind("count", &P::count).at_least(1).describe("poses to emit, one per tick")
      .bind("clearance", &P::clearance).at_least(0.0).in("m").describe("minimum distance to any surface")
      .bind("height", &P::height).with_length(2).in("m").describe("[min, max] world z of the camera")
      .bind("pitch", &P::pitch).with_length(2).in("deg").describe("[min, max] pitch, positive looks down")
      .bind("min_view_distance", &P::min_view_distance).at_least(0.0).in("m")
      .describe("the optical axis must hit a surface at least this far away")
      .bind("max_attempts", &P::max_attempts).at_least(1).describe("rejection-sampling attempts per pose");
  return set;
}

class RandomViewpoints final : public Stage {
 public:
  explicit RandomViewpoints(StageContext& ctx)
      : ctx_(ctx), v_(random_viewpoints_params().read(ctx.params())),
        pitch_lo_(v_.pitch[0] * kDeg), pitch_hi_(v_.pitch[1] * kDeg),
        world_(std::make_shared<const SimWorld>(world_scene(v_.world))) {}

  void process(Io& io) override {
    if (io.tick() == 0) {
      auto w = io.make<WorldHandle>();
      w->world = world_;
      kWorld.emit(io, std::move(w));
    }
    auto pose = io.make<Pose>();
    pose->T_parent_child = sample();
    pose->child_frame_id = "camera";
    kPose.emit(io, std::move(pose));
    if (++emitted_ >= v_.count) io.end_of_stream();
  }

 private:
  /// Rejection sampling: a position uniform in the world's bounds (z in the height range) with
  /// signed distance > clearance, a uniform yaw and pitch, kept when the optical axis sees a
  /// surface no closer than min_view_distance (no views pressed against a wall).
  Eigen::Isometry3d sample() {
    const auto b = world_->bounds();
    const double z_lo = std::max(v_.height[0], b.min().z()), z_hi = std::min(v_.height[1], b.max().z());
    Rng& rng = ctx_.rng();
    for (std::int64_t k = 0; k < v_.max_attempts; ++k) {
      const Eigen::Vector3d p(rng.uniform(b.min().x(), b.max().x()), rng.uniform(b.min().y(), b.max().y()),
                              rng.uniform(z_lo, z_hi));
      const double yaw = rng.uniform(-M_PI, M_PI), pitch = rng.uniform(pitch_lo_, pitch_hi_);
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
  RandomViewpointsParams v_;
  double pitch_lo_, pitch_hi_;  // rad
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
      "axis hits a surface closer than min_view_distance are redrawn. Ends after 'count' poses.");
  spec.outputs = {kWorld.declare("the world (emitted once, at tick 0)"),
                  kPose.declare("T_world_camera of the optical frame (x right, y down, z forward)")};
  add_params(spec, random_viewpoints_params());
  spec.checked_by([](const Params& p, PortTypes&) {
    (void)cached_world_scene(random_viewpoints_params().read(p).world, resource_key(p));
  });
  return spec;
}

}  // namespace augplan::sim
