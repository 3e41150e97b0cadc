// plan.loco — global smoothing of an RRT* path with loco (Oleynikova et al. 2016).
#include <chrono>

#include "augplan/trajectory/global_planning.hpp"
#include "stage_options.hpp"

namespace augplan::trajectory {
namespace {

class LocoStage final : public Stage {
 public:
  explicit LocoStage(StageContext& ctx) : options_(richter_options(ctx.params())) {
    const Params& p = ctx.params();
    loco_.w_smooth = p.real("w_smooth");
    loco_.w_collision = p.real("w_collision");
    loco_.w_goal = p.real("w_goal");
    loco_.potential_margin = p.real("potential_margin");
    loco_.sample_dt = p.real("sample_dt");
    loco_.max_iterations = static_cast<int>(p.integer("max_iterations"));
  }

  void process(Io& io) override {
    auto path = io.input<Path>("path");
    auto handle = io.input<MapHandle>("map");
    if (!path || !io.fresh("path") || !handle || !handle->map) return;
    const auto t0 = std::chrono::steady_clock::now();
    PathTrajectory r;
    if (path->status != PlanStatus::Success) {
      r.status = path->status;
      r.detail = "path: " + path->detail;
    } else {
      r = plan_loco_path(path->waypoints, options_, loco_, *handle->map);
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    emit_result(io, *path, r, ms, "loco");
  }

 private:
  RichterOptions options_;
  LocoPathOptions loco_;
};

}  // namespace

StageSpec loco_spec() {
  StageSpec spec = StageSpec::of<LocoStage>(
      "plan.loco",
      "Oleynikova et al. (IROS 2016) loco as a global smoother: starts from the Richter minimum-snap "
      "solution of the Path and optimises the free derivatives of every interior vertex, positions "
      "included (start and end fixed), for w_smooth J_smooth + w_collision J_collision (+ w_goal J_goal) "
      "with NLopt L-BFGS; J_collision integrates the CHOMP potential of the map distance (epsilon = "
      "collision_radius + potential_margin) weighted by speed, with analytic ESDF gradients. The result "
      "is stretched to v_max / a_max and checked like plan.richter (no insertions). A failed Path gives a "
      "Trajectory with the same status. See docs/trajectory.md.");
  spec.input<Path>("path", "waypoints to smooth (e.g. from plan.rrt_star); each packet is planned")
      .latched_input<MapHandle>("map", "map (ESDF distances and gradients) to optimise and check against")
      .output<Trajectory>("trajectory", "the trajectory, t_start = the tick's time, with status and goal_id")
      .output<Metrics>("report",
                       "status, segments, duration, length, max_speed, max_acceleration, cost_before, cost_after, "
                       "iterations, solve_ms");
  add_common_params(spec)
      .param(ParamSpec::real("w_smooth", 0.1).range(0.0, 1e6).describe("w_d, weight of the smoothness cost (reference: 0.1)"))
      .param(ParamSpec::real("w_collision", 10.0).range(0.0, 1e6).describe("w_c, weight of the collision cost (reference: 10)"))
      .param(ParamSpec::real("w_goal", 0.0).range(0.0, 1e6).describe(
          "w_g; > 0 frees the end position and pulls it to the last waypoint"))
      .param(ParamSpec::real("potential_margin", 0.5).range(1e-3, 10.0).in("m").describe(
          "potential epsilon = collision_radius + this (reference: + 0.5 m)"))
      .param(ParamSpec::real("sample_dt", 0.1).range(1e-3, 1.0).in("s").describe("collision-cost integration step"))
      .param(ParamSpec::integer("max_iterations", 100).range(1, 100000).describe("L-BFGS cost evaluations at most"))
      .checked_by([](const Params& p, PortTypes&) {
        if (p.real("w_smooth") == 0.0 && p.real("w_collision") == 0.0)
          throw ParamError("w_smooth", "w_smooth and w_collision are both 0: nothing to optimise");
      });
  return spec;
}

}  // namespace augplan::trajectory
