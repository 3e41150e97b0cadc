#include "stage_options.hpp"

#include <string>

#include "augplan/trajectory/polynomial.hpp"

namespace augplan::trajectory {

const ParamSet<RichterOptions>& smoother_params() {
  using P = RichterOptions;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("derivative", &P::derivative).range(1, 6)
      .describe("derivative whose squared integral is minimised (4 = snap); polynomial degree 2 * derivative + 1")
      .bind("v_max", &P::v_max).range(0.01, 100.0).in("m/s").describe("speed limit (segment times, scaling)")
      .bind("a_max", &P::a_max).range(0.01, 100.0).in("m/s^2").describe("acceleration limit")
      .bind_choice("time_heuristic", &P::time_heuristic, {{"ramp", TimeHeuristic::Ramp}, {"nfabian", TimeHeuristic::Nfabian}})
      .describe("initial segment times: velocity ramp (trapezoid) or the conservative Nfabian heuristic")
      .bind("respect_limits", &P::respect_limits)
      .describe("stretch segment times until the exact max speed / acceleration are within v_max / a_max")
      .bind("collision_radius", &P::collision_radius).range(0.0, 10.0).in("m")
      .describe("robot radius: the map distance along the trajectory must stay at least this")
      .bind("check_dt", &P::check_dt).range(1e-3, 1.0).in("s").describe("collision-check sampling step")
      .bind("unknown_is_occupied", &P::unknown_is_occupied)
      .describe("space without map distance counts as a collision (and, in loco, as a fixed high potential)");
  return set;
}

void emit_result(Io& io, const Path& path, const PathTrajectory& r, double solve_ms, const char* planner) {
  auto traj = io.make<Trajectory>();
  traj->t_start = io.time();
  traj->goal_id = path.goal_id;
  traj->status = r.status;
  traj->detail = r.detail;
  traj->segments = r.segments;
  auto report = io.make<Metrics>();
  report->label("status", to_string(r.status)).label("planner", planner);
  report->set("goal_id", path.goal_id)
      .set("segments", static_cast<double>(r.segments.size()))
      .set("insertions", r.insertions)
      .set("duration", total_duration(r.segments))
      .set("length", arc_length(r.segments))
      .set("max_speed", r.max_speed)
      .set("max_acceleration", r.max_acceleration)
      .set("cost", r.cost);
  if (std::string(planner) == "loco")
    report->set("cost_before", r.cost_before).set("cost_after", r.cost_after).set("iterations", r.iterations);
  report->set("solve_ms", solve_ms);
  kTrajectory.emit(io, std::move(traj));
  kReport.emit(io, std::move(report));
}

}  // namespace augplan::trajectory
