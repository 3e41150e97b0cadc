// Internal: parameters and ports shared by plan.richter and plan.loco, and the common stage body.
#pragma once

#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/stage.hpp"
#include "augplan/trajectory/global_planning.hpp"

namespace augplan::trajectory {

// The ports both smoothers have (the map is latched in both; only plan.loco requires it).
inline constexpr Input<Path> kPath{"path"};
inline constexpr Input<MapHandle> kMap{"map"};
inline constexpr Output<Trajectory> kTrajectory{"trajectory"};
inline constexpr Output<Metrics> kReport{"report"};

/// The Richter solve and the collision check, as both stages take them from the user.
struct SmootherParams {
  int derivative = 4;  // minimised derivative (4 = snap)
  double v_max = 1.0;  // m/s
  double a_max = 1.0;  // m/s^2
  TimeHeuristic time_heuristic = TimeHeuristic::Ramp;
  bool respect_limits = true;
  double collision_radius = 0.5;  // m
  double check_dt = 0.05;         // s
  bool unknown_is_occupied = true;

  /// The planner's options (max_insertions at its default).
  RichterOptions richter() const;
};

/// derivative, v_max, a_max, time_heuristic, respect_limits, collision_radius, check_dt,
/// unknown_is_occupied.
const ParamSet<SmootherParams>& smoother_params();

/// Trajectory + report of a planned path (t_start = now, status/detail/goal_id set).
void emit_result(Io& io, const Path& path, const PathTrajectory& result, double solve_ms, const char* planner);

}  // namespace augplan::trajectory
