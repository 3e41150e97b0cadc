// sim.mav — a MAV that flies the planner's trajectories with perfect tracking.
#include "augplan/heading_command.hpp"
#include "augplan/input_checks.hpp"
#include "augplan/messages.hpp"
#include "augplan/stage.hpp"
#include "mav_model.hpp"
#include "motion_stages.hpp"
#include "stage_common.hpp"

namespace augplan::motion {
namespace {

MavParams mav_params(const Params& p) {
  MavParams m;
  const auto& s = p.get<std::vector<double>>("start_position");
  m.start_position = Eigen::Vector3d(s[0], s[1], s[2]);
  m.start_yaw = p.real("start_yaw") * kDegToRad;
  m.yaw_follows_velocity = p.str("yaw") != "fixed";
  m.yaw_commanded = p.str("yaw") == "command";
  m.max_yaw_rate = p.real("max_yaw_rate") * kDegToRad;
  m.yaw_time_constant = p.real("yaw_time_constant");
  m.min_speed_for_yaw = p.real("min_speed_for_yaw");
  if (!(m.max_yaw_rate > 0)) throw ParamError("max_yaw_rate", "must be > 0 deg/s");
  return m;
}

class Mav final : public Stage {
 public:
  explicit Mav(StageContext& ctx)
      : sim_(mav_params(ctx.params())), T_body_camera_(camera_mount_from(ctx.params()).T_body_camera()) {}

  void process(Io& io) override {
    // A trial's start (e.g. from plan.mission) places the vehicle until it has flown anything.
    if (auto start = io.input<VehicleState>("start"); start && start != start_ && !last_) {
      start_ = start;
      sim_.reset(start->position, start->yaw);
    }
    // The input is latched (or a back edge): the same packet stays visible on later ticks,
    // so a new trajectory is recognised by identity.
    auto traj = io.input<Trajectory>("trajectory");
    if (traj && traj != last_) {
      last_ = traj;
      sim_.set_trajectory(traj);
    }
    if (auto h = io.input<HeadingCommand>("heading")) sim_.set_heading(h->yaw);
    emit_vehicle(io, sim_.step(io.time()), T_body_camera_);
  }

 private:
  MavSimulator sim_;
  Eigen::Isometry3d T_body_camera_;
  std::shared_ptr<const Trajectory> last_;
  std::shared_ptr<const VehicleState> start_;
};

}  // namespace

StageSpec mav_spec() {
  StageSpec s = StageSpec::of<Mav>(
      "sim.mav",
      "MAV with perfect trajectory tracking. Hovers at start_position until a trajectory "
      "arrives; a new trajectory replaces the current one at its t_start (absolute time); after "
      "a trajectory ends it holds the final position. Yaw follows the velocity direction "
      "(or the heading input with yaw: command), smoothed and rate limited, unless the vehicle is slow. Runs every tick (never ends the "
      "stream: bound the run with clock.duration or a mission stage).");
  s.latched_input<Trajectory>("trajectory", "trajectories to fly (usually a back edge from the planner)", false)
      .latched_input<VehicleState>("start", "start of the trial (position, yaw): replaces start_position until the first trajectory", false)
      .latched_input<HeadingCommand>("heading", "commanded heading (yaw: command), usually a back edge from the planner", false)
      .output<VehicleState>("state", "position, velocity, acceleration, yaw")
      .output<Pose>("pose", "T_world_body (body x forward, y left, z up)")
      .output<Pose>("camera_pose", "T_world_camera of the camera optical frame")
      .param(ParamSpec::reals("start_position", {0, 0, 1}).with_length(3).range(-kMaxCoordinate, kMaxCoordinate)
                 .in("m").describe("hover position before the first trajectory"))
      .param(ParamSpec::real("start_yaw", 0.0).in("deg").describe("initial heading"))
      .param(ParamSpec::string("yaw", "velocity").one_of({"velocity", "fixed", "command"}).describe(
          "velocity: turn towards the direction of travel; fixed: keep start_yaw; command: turn "
          "towards the heading input at any speed (velocity until the first command)"))
      .param(ParamSpec::real("max_yaw_rate", 90.0).at_least(1e-6).in("deg/s").describe("yaw rate limit"))
      .param(ParamSpec::real("yaw_time_constant", 0.25).at_least(0.0).in("s").describe("first-order smoothing of the heading (0: none)"))
      .param(ParamSpec::real("min_speed_for_yaw", 0.2).at_least(0.0).in("m/s").describe("below this horizontal speed the heading is kept"));
  add_camera_mount_params(s);
  s.checked_by([](const Params& p, PortTypes&) { mav_params(p); });
  return s;
}

}  // namespace augplan::motion
