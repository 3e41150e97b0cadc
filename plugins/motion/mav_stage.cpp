// sim.mav — a MAV that flies the planner's trajectories with perfect tracking.
#include "augplan/heading_command.hpp"
#include "augplan/input_checks.hpp"
#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/stage.hpp"
#include "mav_model.hpp"
#include "motion_stages.hpp"
#include "stage_common.hpp"

namespace augplan::motion {
namespace {

constexpr Input<Trajectory> kTrajectory{"trajectory"};
constexpr Input<VehicleState> kStart{"start"};
constexpr Input<HeadingCommand> kHeading{"heading"};

enum class YawMode { Velocity, Fixed, Command };

/// The stage's parameters: the simulator's options held whole (angles in radians, bound under
/// names in degrees), the yaw mode that sets its two switches, and the camera mount.
struct MavStageParams {
  MavParams mav;
  YawMode yaw = YawMode::Velocity;
  CameraMountParams camera;

  MavParams simulator() const {
    MavParams m = mav;
    m.yaw_follows_velocity = yaw != YawMode::Fixed;
    m.yaw_commanded = yaw == YawMode::Command;
    return m;
  }
};

const ParamSet<MavStageParams>& mav_params() {
  using P = MavStageParams;
  using M = MavParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("start_position", &P::mav, &M::start_position).range(-kMaxCoordinate, kMaxCoordinate).in("m")
      .describe("hover position before the first trajectory")
      .bind("start_yaw", &P::mav, &M::start_yaw).scaled(kDegToRad).in("deg").describe("initial heading")
      .bind_choice("yaw", &P::yaw, {{"velocity", YawMode::Velocity}, {"fixed", YawMode::Fixed}, {"command", YawMode::Command}})
      .describe("velocity: turn towards the direction of travel; fixed: keep start_yaw; command: turn "
                "towards the heading input at any speed (velocity until the first command)")
      .bind("max_yaw_rate", &P::mav, &M::max_yaw_rate).scaled(kDegToRad).at_least(1e-6).in("deg/s").describe("yaw rate limit")
      .bind("yaw_time_constant", &P::mav, &M::yaw_time_constant).at_least(0.0).in("s")
      .describe("first-order smoothing of the heading (0: none)")
      .bind("min_speed_for_yaw", &P::mav, &M::min_speed_for_yaw).at_least(0.0).in("m/s")
      .describe("below this horizontal speed the heading is kept")
      .include(&P::camera, camera_mount_params());
  return set;
}

class Mav final : public Stage {
 public:
  explicit Mav(StageContext& ctx) : Mav(mav_params().read(ctx.params())) {}

  void process(Io& io) override {
    // A trial's start (e.g. from plan.mission) places the vehicle until it has flown anything.
    if (auto start = kStart(io); start && start != start_ && !last_) {
      start_ = start;
      sim_.reset(start->position, start->yaw);
    }
    // The input is latched (or a back edge): the same packet stays visible on later ticks,
    // so a new trajectory is recognised by identity.
    auto traj = kTrajectory(io);
    if (traj && traj != last_) {
      last_ = traj;
      sim_.set_trajectory(traj);
    }
    if (auto h = kHeading(io)) sim_.set_heading(h->yaw);
    emit_vehicle(io, sim_.step(io.time()), T_body_camera_);
  }

 private:
  explicit Mav(const MavStageParams& p) : sim_(p.simulator()), T_body_camera_(p.camera.mount().T_body_camera()) {}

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
  s.inputs = {kTrajectory.latched("trajectories to fly (usually a back edge from the planner)", false),
              kStart.latched("start of the trial (position, yaw): replaces start_position until the first trajectory", false),
              kHeading.latched("commanded heading (yaw: command), usually a back edge from the planner", false)};
  s.outputs = {kState.declare("position, velocity, acceleration, yaw"),
               kPose.declare("T_world_body (body x forward, y left, z up)"),
               kCameraPose.declare("T_world_camera of the camera optical frame")};
  add_params(s, mav_params());
  return s;
}

}  // namespace augplan::motion
