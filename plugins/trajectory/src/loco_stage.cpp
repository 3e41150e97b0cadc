// plan.loco — global smoothing of an RRT* path with loco (Oleynikova et al. 2016).
#include <chrono>

#include "augplan/trajectory/global_planning.hpp"
#include "stage_options.hpp"

namespace augplan::trajectory {
namespace {

struct LocoParams {
  RichterOptions smoother;
  LocoPathOptions loco;

  void validate() const {
    if (loco.w_smooth == 0.0 && loco.w_collision == 0.0)
      throw ParamError("w_smooth", "w_smooth and w_collision are both 0: nothing to optimise");
  }
};

const ParamSet<LocoParams>& loco_params() {
  using P = LocoParams;
  using L = LocoPathOptions;
  static const ParamSet<P> set = ParamSet<P>()
      .include(&P::smoother, smoother_params())
      .bind("w_smooth", &P::loco, &L::w_smooth).range(0.0, 1e6).describe("w_d, weight of the smoothness cost (reference: 0.1)")
      .bind("w_collision", &P::loco, &L::w_collision).range(0.0, 1e6).describe("w_c, weight of the collision cost (reference: 10)")
      .bind("w_goal", &P::loco, &L::w_goal).range(0.0, 1e6).describe("w_g; > 0 frees the end position and pulls it to the last waypoint")
      .bind("potential_margin", &P::loco, &L::potential_margin).range(1e-3, 10.0).in("m")
      .describe("potential epsilon = collision_radius + this (reference: + 0.5 m)")
      .bind("sample_dt", &P::loco, &L::sample_dt).range(1e-3, 1.0).in("s").describe("collision-cost integration step")
      .bind("max_iterations", &P::loco, &L::max_iterations).range(1, 100000).describe("L-BFGS cost evaluations at most");
  return set;
}

class LocoStage final : public Stage {
 public:
  explicit LocoStage(StageContext& ctx) : LocoStage(loco_params().read(ctx.params())) {}

  void process(Io& io) override {
    auto path = kPath(io);
    auto handle = kMap(io);
    if (!path || !kPath.fresh(io) || !handle || !handle->map) return;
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
  explicit LocoStage(const LocoParams& p) : options_(p.smoother), loco_(p.loco) {}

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
  spec.inputs = {kPath.declare("waypoints to smooth (e.g. from plan.rrt_star); each packet is planned"),
                 kMap.latched("map (ESDF distances and gradients) to optimise and check against")};
  spec.outputs = {kTrajectory.declare("the trajectory, t_start = the tick's time, with status and goal_id"),
                  kReport.declare("status, segments, duration, length, max_speed, max_acceleration, cost_before, "
                                  "cost_after, iterations, solve_ms")};
  add_params(spec, loco_params());
  return spec;
}

}  // namespace augplan::trajectory
