// Internal: parameters shared by plan.richter and plan.loco, and the common stage body.
#pragma once

#include <string>

#include "augplan/messages.hpp"
#include "augplan/stage.hpp"
#include "augplan/trajectory/global_planning.hpp"

namespace augplan::trajectory {

/// Adds derivative, v_max, a_max, time_heuristic, respect_limits, collision_radius, check_dt,
/// unknown_is_occupied.
StageSpec& add_common_params(StageSpec& spec);
RichterOptions richter_options(const Params& p);

/// Trajectory + report of a planned path (t_start = now, status/detail/goal_id set).
void emit_result(Io& io, const Path& path, const PathTrajectory& result, double solve_ms, const char* planner);

}  // namespace augplan::trajectory
