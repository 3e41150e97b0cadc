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

/// The Richter solve and the collision check as both stages take them from the user: derivative,
/// v_max, a_max, time_heuristic, respect_limits, collision_radius, check_dt, unknown_is_occupied
/// (RichterOptions but max_insertions, plan.richter's own).
const ParamSet<RichterOptions>& smoother_params();

/// Trajectory + report of a planned path (t_start = now, status/detail/goal_id set).
void emit_result(Io& io, const Path& path, const PathTrajectory& result, double solve_ms, const char* planner);

}  // namespace augplan::trajectory
