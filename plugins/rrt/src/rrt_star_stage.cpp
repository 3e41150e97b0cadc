// plan.rrt_star — one RRT* request per Goal packet, on the newest map.
#include <spdlog/spdlog.h>

#include <optional>
#include <vector>

#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/rrt/rrt_star_planner.hpp"
#include "augplan/stage.hpp"

namespace augplan::rrt {
namespace {

constexpr Input<Goal> kGoal{"goal"};
constexpr Input<VehicleState> kStart{"start"};
constexpr Input<MapHandle> kMap{"map"};
constexpr Output<Path> kPath{"path"};
constexpr Output<Metrics> kReport{"report"};

/// The stage's parameters: the planner's options held whole (bounds as a list; the seed is the
/// stage's) and the start.
struct RrtStarParams {
  RrtStarOptions rrt;
  std::optional<std::vector<double>> bounds;  // [xmin, ymin, zmin, xmax, ymax, zmax]
  std::optional<Eigen::Vector3d> start;

  void validate() const {
    if (bounds) {
      const auto& v = *bounds;
      if (!(v[0] < v[3] && v[1] < v[4] && v[2] < v[5]))
        throw ParamError("bounds", "expected [xmin, ymin, zmin, xmax, ymax, zmax] with min < max on every axis");
    }
  }

  RrtStarOptions options() const {
    RrtStarOptions o = rrt;
    if (bounds) {
      const auto& b = *bounds;
      o.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(b[0], b[1], b[2]), Eigen::Vector3d(b[3], b[4], b[5]));
    }
    return o;
  }
};

const ParamSet<RrtStarParams>& rrt_star_params() {
  using P = RrtStarParams;
  using R = RrtStarOptions;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("collision_radius", &P::rrt, &R::collision_radius).range(0.0, 100.0).in("m")
      .describe("a state is valid when its ESDF distance exceeds this")
      .bind("bounds", &P::bounds).with_length(6).in("m")
      .describe("planning box [xmin, ymin, zmin, xmax, ymax, zmax], intersected with the map's bounds")
      .bind("start", &P::start).in("m").describe("start position when no 'start' input is connected or has arrived")
      .bind("time_limit", &P::rrt, &R::time_limit).range(1e-3, 3600.0).in("s").describe("wall-clock budget per request (the paper: 5 s)")
      .bind("max_iterations", &P::rrt, &R::max_iterations).range(0, 1e9)
      .describe("iteration budget per request (0 = none); when it ends the search first, results are "
                "reproducible independently of CPU speed")
      .bind("stop_at_first_solution", &P::rrt, &R::stop_at_first_solution).describe("end at the first exact solution")
      .bind("simplify", &P::rrt, &R::simplify).describe("OMPL PathSimplifier: reduceVertices, shortcutPath")
      .bind("range", &P::rrt, &R::range).range(0.0, 1e3).in("m")
      .describe("longest tree edge; 0 = OMPL's default (a fraction of the bounds' extent)")
      .bind("goal_bias", &P::rrt, &R::goal_bias).range(0.0, 1.0).describe("probability of sampling the goal")
      .bind("check_step", &P::rrt, &R::check_step).range(0.0, 10.0).in("m")
      .describe("distance between checked points along segments; 0 = half the map resolution");
  return set;
}

class RrtStarStage final : public Stage {
 public:
  explicit RrtStarStage(StageContext& ctx)
      : ctx_(ctx), params_(rrt_star_params().read(ctx.params())), opts_(params_.options()) {}

  void process(Io& io) override {
    if (auto s = kStart(io)) start_ = s;
    auto goal = kGoal(io);
    if (!goal || !kGoal.fresh(io)) return;
    auto map = kMap(io);

    auto path = io.make<Path>();
    path->goal_id = goal->id;
    auto report = io.make<Metrics>();
    report->set("goal_id", goal->id);

    std::optional<Eigen::Vector3d> start;
    if (start_) start = start_->position;
    else if (params_.start) start = params_.start;

    if (!map || !map->map) {
      path->status = PlanStatus::Failed;
      path->detail = "no map";
    } else if (!start) {
      path->status = PlanStatus::StartInvalid;
      path->detail = "no start: connect 'start' or set the 'start' parameter";
    } else {
      RrtStarOptions o = opts_;
      // One seed per request, from the stage seed: the n-th plan of a run is reproducible.
      o.seed = derive_seed(ctx_.seed(), "request " + std::to_string(requests_));
      const RrtStarResult r = plan_rrt_star(*map->map, *start, goal->position, o);
      path->status = r.status;
      path->detail = r.detail;
      path->waypoints = r.waypoints;
      report->set("planning_ms", 1e3 * r.planning_s)
          .set("path_length", r.path_length)
          .set("waypoints", static_cast<double>(r.waypoints.size()))
          .set("raw_waypoints", static_cast<double>(r.raw_waypoints))
          .set("vertices", static_cast<double>(r.tree_vertices))
          .set("iterations", static_cast<double>(r.iterations))
          .set("solution_cost", r.solution_cost)
          .label("termination", to_string(r.termination));
      ctx_.log().log(r.status == PlanStatus::Success ? spdlog::level::info : spdlog::level::warn,
                     "goal {}: {} ({} iterations, {} vertices, {:.1f} ms, {} waypoints, {:.2f} m){}{}", goal->id,
                     augplan::to_string(r.status), r.iterations, r.tree_vertices, 1e3 * r.planning_s,
                     r.waypoints.size(), r.path_length, r.detail.empty() ? "" : ": ", r.detail);
    }
    ++requests_;
    report->set("success", path->status == PlanStatus::Success ? 1.0 : 0.0)
        .label("status", augplan::to_string(path->status));
    if (!path->detail.empty()) report->label("detail", path->detail);
    kPath.emit(io, std::move(path));
    kReport.emit(io, std::move(report));
  }

 private:
  StageContext& ctx_;
  RrtStarParams params_;
  RrtStarOptions opts_;
  std::shared_ptr<const VehicleState> start_;
  std::int64_t requests_ = 0;
};

}  // namespace

StageSpec rrt_star_spec() {
  StageSpec s = StageSpec::of<RrtStarStage>(
      "plan.rrt_star",
      "RRT* (OMPL) in R^3 on a map: a state is valid inside the map's bounds (optionally narrowed), in "
      "known, non-occupied space with ESDF distance > collision_radius (unknown counts as occupied); "
      "segments are checked every check_step (half a voxel). Plans once per Goal packet from the "
      "latched start state (or the 'start' parameter); simplifies the path (reduceVertices + shortcut) "
      "and re-checks it. Ends by time_limit (wall clock), max_iterations or the first exact solution; "
      "with max_iterations binding, the path depends only on the seed. Outcomes: Success, StartInvalid, "
      "GoalInvalid, NoPath (iteration budget spent), Timeout (time limit spent), Failed (no map).");
  s.inputs = {kGoal.declare("a planning request (triggers a plan)"),
              kStart.latched("start position (newest state); else the 'start' parameter", false),
              kMap.latched("the map to plan on (newest snapshot)", true)};
  s.outputs = {kPath.declare("waypoints start..goal when Success; status, detail and goal_id always"),
               kReport.declare("success, status, planning_ms, path_length, vertices, iterations, solution_cost")};
  add_params(s, rrt_star_params());
  s.checked_by([](const Params& p, PortTypes& t) {
    const RrtStarParams params = rrt_star_params().read(p);
    if (!params.start && t.inputs.count(kStart.name()) == 0)
      throw ParamError("start", "plan.rrt_star needs a start: connect input 'start' or set parameter 'start'");
  });
  return s;
}

}  // namespace augplan::rrt
