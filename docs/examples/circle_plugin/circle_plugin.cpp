// An out-of-tree augplan plugin (libaugplan_circle) with three stages:
//   example.circle_path   a source: a body moving on a horizontal circle (Pose every tick)
//   example.path_length   measures the distance travelled along any Pose stream (Metrics)
//   example.lap_counter   emits a CircleLap (custom message, circle_lap.hpp) per completed lap
// The snippets of docs/writing-plugins.md are the regions between "[doc:NAME]" and "[doc:end]";
// tests/framework/check_doc_snippets.py checks that the doc shows them byte for byte.
// [doc:params]
#include <augplan/messages.hpp>
#include <augplan/param_set.hpp>
#include <augplan/plugin.hpp>
#include <augplan/ports.hpp>
#include <cmath>
#include <numbers>
#include <optional>

#include "circle_lap.hpp"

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
constexpr Output<circle_example::CircleLap> kLapOut{"lap"};
// [doc:end]

// [doc:stage]
class CirclePath final : public Stage {
 public:
  // Parameters arrive validated against the spec; read() fills the struct.
  explicit CirclePath(StageContext& ctx) : p_(circle_params().read(ctx.params())) {}

  void process(Io& io) override {  // once per tick: a source runs every tick
    const double angle = p_.speed / p_.radius * io.time();  // rad
    auto pose = io.make<Pose>();                              // stamped with io.time()
    pose->T_parent_child.translation() =
        Eigen::Vector3d(p_.radius * std::cos(angle), p_.radius * std::sin(angle), p_.height);
    // Face along the direction of travel (tangent of the circle).
    pose->T_parent_child.linear() =
        Eigen::AngleAxisd(angle + std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    kPoseOut.emit(io, pose);  // immutable from here on
  }

 private:
  CircleParams p_;
};
// [doc:end]

// [doc:metrics_stage]
class PathLength final : public Stage {
 public:
  explicit PathLength(StageContext& ctx) : ctx_(ctx) {}

  void process(Io& io) override {
    const Eigen::Vector3d p = kPoseIn(io)->T_parent_child.translation();  // required: never null here
    if (last_) length_ += (p - *last_).norm();
    last_ = p;
    auto m = io.make<Metrics>();
    m->set("path_length", length_);  // one record per tick in metrics.json
    kMetrics.emit(io, m);
  }

  void finish() override {
    Metrics total;
    total.set("path_length", length_);
    ctx_.report(total);  // lands in the run's metrics file as a summary record
  }

 private:
  StageContext& ctx_;  // outlives the stage
  std::optional<Eigen::Vector3d> last_;
  double length_ = 0.0;
};
// [doc:end]

// [doc:emit_custom]
// Counts turns of the body around the world origin and emits a CircleLap for each full turn.
class LapCounter final : public Stage {
 public:
  explicit LapCounter(StageContext&) {}

  void process(Io& io) override {
    const Eigen::Vector3d p = kPoseIn(io)->T_parent_child.translation();
    const double angle = std::atan2(p.y(), p.x());
    if (!last_angle_) {
      last_angle_ = angle;
      lap_start_ = io.time();
      return;
    }
    // The shortest turn between two poses: a body turns less than half a circle per tick.
    const double step = std::remainder(angle - *last_angle_, 2 * std::numbers::pi);
    last_angle_ = angle;
    turned_ += step;
    if (std::abs(turned_) < 2 * std::numbers::pi * (laps_ + 1)) return;
    ++laps_;
    auto lap = io.make<circle_example::CircleLap>();
    lap->lap = laps_;
    lap->duration = io.time() - lap_start_;
    lap_start_ = io.time();
    kLapOut.emit(io, lap);
  }

 private:
  std::optional<double> last_angle_;  // rad
  double turned_ = 0.0;               // rad, signed, since the first pose
  double lap_start_ = 0.0;            // s
  int laps_ = 0;
};
// [doc:end]

}  // namespace

// [doc:entry]
AUGPLAN_PLUGIN("circle_plugin", "1.0.0") {
  StageSpec circle = StageSpec::of<CirclePath>("example.circle_path", "A body moving on a horizontal circle.");
  circle.outputs = {kPoseOut.declare("the body pose in the world, facing along the path")};
  add_params(circle, circle_params());
  registry.add(circle);

  StageSpec length = StageSpec::of<PathLength>("example.path_length", "Distance travelled along a Pose stream.");
  length.inputs = {kPoseIn.declare("poses")};
  length.outputs = {kMetrics.declare("path_length so far (m)")};
  registry.add(length);

  StageSpec laps = StageSpec::of<LapCounter>("example.lap_counter", "One CircleLap per turn around the origin.");
  laps.inputs = {kPoseIn.declare("poses of a body circling the world origin")};
  laps.outputs = {kLapOut.declare("the lap just completed")};
  registry.add(laps);
}
// [doc:end]
