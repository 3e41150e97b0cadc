#include "stage_options.hpp"

#include "augplan/trajectory/polynomial.hpp"

namespace augplan::trajectory {

StageSpec& add_common_params(StageSpec& spec) {
  return spec
      .param(ParamSpec::integer("derivative", 4).range(1, 6).describe(
          "derivative whose squared integral is minimised (4 = snap); polynomial degree 2 * derivative + 1"))
      .param(ParamSpec::real("v_max", 1.0).range(0.01, 100.0).in("m/s").describe("speed limit (segment times, scaling)"))
      .param(ParamSpec::real("a_max", 1.0).range(0.01, 100.0).in("m/s^2").describe("acceleration limit"))
      .param(ParamSpec::string("time_heuristic", "ramp")
                 .one_of({"ramp", "nfabian"})
                 .describe("initial segment times: velocity ramp (trapezoid) or the conservative Nfabian heuristic"))
      .param(ParamSpec::boolean("respect_limits", true).describe(
          "stretch segment times until the exact max speed / acceleration are within v_max / a_max"))
      .param(ParamSpec::real("collision_radius", 0.5).range(0.0, 10.0).in("m").describe(
          "robot radius: the map distance along the trajectory must stay at least this"))
      .param(ParamSpec::real("check_dt", 0.05).range(1e-3, 1.0).in("s").describe("collision-check sampling step"))
      .param(ParamSpec::boolean("unknown_is_occupied", true).describe(
          "space without map distance counts as a collision (and, in loco, as a fixed high potential)"));
}

RichterOptions richter_options(const Params& p) {
  RichterOptions o;
  o.derivative = static_cast<int>(p.integer("derivative"));
  o.v_max = p.real("v_max");
  o.a_max = p.real("a_max");
  o.time_heuristic = time_heuristic_from(p.str("time_heuristic"));
  o.respect_limits = p.boolean("respect_limits");
  o.collision_radius = p.real("collision_radius");
  o.check_dt = p.real("check_dt");
  o.unknown_is_occupied = p.boolean("unknown_is_occupied");
  return o;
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
  io.emit<Trajectory>("trajectory", std::move(traj));
  io.emit<Metrics>("report", std::move(report));
}

}  // namespace augplan::trajectory
