// augplan motion — a micro aerial vehicle that tracks polynomial trajectories perfectly.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "augplan/messages.hpp"

namespace augplan::motion {

struct MavParams {
  Eigen::Vector3d start_position{0.0, 0.0, 1.0};  // m, hover point before any trajectory
  double start_yaw = 0.0;                         // rad
  bool yaw_follows_velocity = true;               // false: yaw stays at start_yaw
  /// Turn toward the last set_heading() instead (velocity behaviour until the first command).
  bool yaw_commanded = false;
  double max_yaw_rate = 1.5707963267948966;       // rad/s (90 deg/s)
  double yaw_time_constant = 0.25;                // s, first-order smoothing of the heading (0: none)
  double min_speed_for_yaw = 0.2;                 // m/s horizontal; slower: keep the heading
};

/// Perfect trajectory tracking: the state is the trajectory's value at the current time.
///  * Before any trajectory: hover at start_position (zero velocity).
///  * A new trajectory replaces the current one at its t_start (at once when t_start has passed);
///    until then the current one (or the hover) goes on. An empty trajectory means "stop here".
///  * After a trajectory's end: hold its final position.
/// Yaw turns towards the horizontal velocity direction (yaw_commanded: the commanded heading, at
/// any speed), low-pass filtered and rate limited; below min_speed_for_yaw the velocity heading
/// is kept.
class MavSimulator {
 public:
  explicit MavSimulator(MavParams params);

  /// Places the vehicle at rest at `position` with heading `yaw` (rad), dropping any trajectory.
  /// For setting a trial's start before the first trajectory; not a flight manoeuvre.
  void reset(const Eigen::Vector3d& position, double yaw);
  /// Queues `trajectory` (t_start = absolute simulated time). Null is ignored.
  void set_trajectory(std::shared_ptr<const Trajectory> trajectory);
  /// Commanded heading (rad), used when params.yaw_commanded: the yaw turns toward it, smoothed
  /// and rate limited like the velocity heading, at any speed.
  void set_heading(double yaw) { heading_ = yaw; }
  /// Advances to absolute time t (s; non-decreasing across calls) and returns the state there.
  VehicleState step(double t);

  /// The trajectory currently flown (null while hovering/holding without one).
  const Trajectory* active() const { return active_.get(); }

 private:
  MavParams params_;
  std::shared_ptr<const Trajectory> active_;
  std::shared_ptr<const Trajectory> pending_;
  Eigen::Vector3d hold_;  // position held when no trajectory is active
  double yaw_;
  std::optional<double> last_t_;
  std::optional<double> heading_;
  Eigen::Vector3d last_position_;
};

}  // namespace augplan::motion
