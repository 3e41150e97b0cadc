// An out-of-tree augplan plugin with two stages:
//   example.circle_path   a source: a body moving on a horizontal circle (Pose every tick)
//   example.path_length   measures the distance travelled along any Pose stream (Metrics)
#include <augplan/messages.hpp>
#include <augplan/param_set.hpp>
#include <augplan/plugin.hpp>
#include <augplan/ports.hpp>
#include <cmath>
#include <numbers>

namespace {

using namespace augplan;

// The option struct is the one place of each parameter's name, type and default.
struct CircleParams {
  double radius = 1.0;  // m
  double height = 1.5;  // m
  double speed = 0.5;   // m/s
};

// Each member bound once, with its range, unit and doc; the StageSpec and the stage use this.
const ParamSet<CircleParams>& circle_params() {
  static const ParamSet<CircleParams> set = ParamSet<CircleParams>()
      .bind("radius", &CircleParams::radius).range(0.01, 1000).in("m").describe("circle radius")
      .bind("height", &CircleParams::height).in("m").describe("height above z = 0")
      .bind("speed", &CircleParams::speed).range(0, 100).in("m/s").describe("speed along the circle");
  return set;
}

// Ports: name and message type written once, used in the spec and in process().
constexpr Output<Pose> kPoseOut{"pose"};
constexpr Input<Pose> kPoseIn{"pose"};
constexpr Output<Metrics> kMetrics{"metrics"};

class CirclePath final : public Stage {
 public:
  explicit CirclePath(StageContext& ctx) : p_(circle_params().read(ctx.params())) {}

  void process(Io& io) override {
    const double angle = p_.speed / p_.radius * io.time();  // rad
    auto pose = io.make<Pose>();
    pose->T_world_body.translation() =
        Eigen::Vector3d(p_.radius * std::cos(angle), p_.radius * std::sin(angle), p_.height);
    // Face along the direction of travel (tangent of the circle).
    pose->T_world_body.linear() =
        Eigen::AngleAxisd(angle + std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    kPoseOut.emit(io, pose);
  }

 private:
  CircleParams p_;
};

class PathLength final : public Stage {
 public:
  explicit PathLength(StageContext& ctx) : ctx_(ctx) {}

  void process(Io& io) override {
    const Eigen::Vector3d p = kPoseIn(io)->T_world_body.translation();  // required: never null here
    if (last_) length_ += (p - *last_).norm();
    last_ = p;
    auto m = io.make<Metrics>();
    m->set("path_length", length_);
    kMetrics.emit(io, m);
  }

  void finish() override {
    Metrics total;
    total.set("path_length", length_);
    ctx_.report(total);  // lands in the run's metrics file as a summary record
  }

 private:
  StageContext& ctx_;
  std::optional<Eigen::Vector3d> last_;
  double length_ = 0.0;
};

}  // namespace

AUGPLAN_PLUGIN("circle_plugin", "1.0.0") {
  StageSpec circle = StageSpec::of<CirclePath>("example.circle_path", "A body moving on a horizontal circle.");
  circle.outputs = {kPoseOut.declare("T_world_body, facing along the path")};
  add_params(circle, circle_params());
  registry.add(circle);

  StageSpec length = StageSpec::of<PathLength>("example.path_length", "Distance travelled along a Pose stream.");
  length.inputs = {kPoseIn.declare("poses")};
  length.outputs = {kMetrics.declare("path_length so far (m)")};
  registry.add(length);
}
