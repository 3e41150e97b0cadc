// plan.richter — minimum-snap trajectory through an RRT* path, with waypoint insertion.
#include <chrono>

#include "augplan/trajectory/global_planning.hpp"
#include "stage_options.hpp"

namespace augplan::trajectory {
namespace {

struct RichterParams {
  RichterOptions richter;
};

const ParamSet<RichterParams>& richter_params() {
  using P = RichterParams;
  static const ParamSet<P> set = ParamSet<P>()
      .include(&P::richter, smoother_params())
      .bind("max_insertions", &P::richter, &RichterOptions::max_insertions).range(0, 1000)
      .describe("midpoints inserted into colliding segments before giving up (in_collision)");
  return set;
}

class RichterStage final : public Stage {
 public:
  explicit RichterStage(StageContext& ctx) : options_(richter_params().read(ctx.params()).richter) {}

  void process(Io& io) override {
    auto path = kPath(io);
    if (!path || !kPath.fresh(io)) return;
    auto handle = kMap(io);
    const MapQuery* map = handle && handle->map ? handle->map.get() : nullptr;
    const auto t0 = std::chrono::steady_clock::now();
    PathTrajectory r;
    if (path->status != PlanStatus::Success) {
      r.status = path->status;
      r.detail = "path: " + path->detail;
    } else {
      r = plan_richter(path->waypoints, options_, map);
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    emit_result(io, *path, r, ms, "richter");
  }

 private:
  RichterOptions options_;
};

}  // namespace

StageSpec richter_spec() {
  StageSpec spec = StageSpec::of<RichterStage>(
      "plan.richter",
      "Richter, Bry & Roy (ISRR 2013): piecewise polynomials through the waypoints of a Path, minimising "
      "the integral of the squared snap (configurable derivative), solved in closed form as an unconstrained "
      "QP over the free vertex derivatives; rest to rest. Segment times from v_max / a_max, stretched to "
      "meet both limits exactly (maxima from polynomial roots). With a map, the trajectory is checked by "
      "sampling; a colliding segment gets its midpoint inserted and the QP is re-solved, up to "
      "max_insertions. A failed Path gives a Trajectory with the same status and no segments. "
      "See docs/trajectory.md.");
  spec.inputs = {kPath.declare("waypoints to smooth (e.g. from plan.rrt_star); each packet is planned"),
                 kMap.latched("map for the collision check (none: unchecked)", false)};
  spec.outputs = {kTrajectory.declare("the trajectory, t_start = the tick's time, with status and goal_id"),
                  kReport.declare("status, segments, insertions, duration, length, max_speed, max_acceleration, solve_ms")};
  add_params(spec, richter_params());
  return spec;
}

}  // namespace augplan::trajectory
