// plan.rrt_star — one RRT* request per Goal packet, on the newest map.
#include <spdlog/spdlog.h>

#include "augplan/messages.hpp"
#include "augplan/rrt/rrt_star_planner.hpp"
#include "augplan/stage.hpp"

namespace augplan::rrt {
namespace {

Eigen::Vector3d vec3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

class RrtStarStage final : public Stage {
 public:
  explicit RrtStarStage(StageContext& ctx) : ctx_(ctx) {
    const Params& p = ctx.params();
    opts_.collision_radius = p.real("collision_radius");
    opts_.time_limit = p.real("time_limit");
    opts_.max_iterations = p.integer("max_iterations");
    opts_.stop_at_first_solution = p.boolean("stop_at_first_solution");
    opts_.simplify = p.boolean("simplify");
    opts_.range = p.real("range");
    opts_.goal_bias = p.real("goal_bias");
    opts_.check_step = p.real("check_step");
    if (p.has("bounds")) {
      const auto& b = p.get<std::vector<double>>("bounds");
      opts_.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(b[0], b[1], b[2]), Eigen::Vector3d(b[3], b[4], b[5]));
    }
    if (p.has("start")) start_param_ = vec3(p.get<std::vector<double>>("start"));
  }

  void process(Io& io) override {
    if (auto s = io.input<VehicleState>("start")) start_ = s;
    auto goal = io.input<Goal>("goal");
    if (!goal || !io.fresh("goal")) return;
    auto map = io.input<MapHandle>("map");

    auto path = io.make<Path>();
    path->goal_id = goal->id;
    auto report = io.make<Metrics>();
    report->set("goal_id", goal->id);

    std::optional<Eigen::Vector3d> start;
    if (start_) start = start_->position;
    else if (start_param_) start = start_param_;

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
    io.emit<Path>("path", std::move(path));
    io.emit<Metrics>("report", std::move(report));
  }

 private:
  StageContext& ctx_;
  RrtStarOptions opts_;
  std::optional<Eigen::Vector3d> start_param_;
  std::shared_ptr<const VehicleState> start_;
  std::int64_t requests_ = 0;
};

}  // namespace

StageSpec rrt_star_spec() {
  return StageSpec::of<RrtStarStage>(
             "plan.rrt_star",
             "RRT* (OMPL) in R^3 on a map: a state is valid inside the map's bounds (optionally narrowed), in "
             "known, non-occupied space with ESDF distance > collision_radius (unknown counts as occupied); "
             "segments are checked every check_step (half a voxel). Plans once per Goal packet from the "
             "latched start state (or the 'start' parameter); simplifies the path (reduceVertices + shortcut) "
             "and re-checks it. Ends by time_limit (wall clock), max_iterations or the first exact solution; "
             "with max_iterations binding, the path depends only on the seed. Outcomes: Success, StartInvalid, "
             "GoalInvalid, NoPath (iteration budget spent), Timeout (time limit spent), Failed (no map).")
      .input<Goal>("goal", "a planning request (triggers a plan)")
      .latched_input<VehicleState>("start", "start position (newest state); else the 'start' parameter", false)
      .latched_input<MapHandle>("map", "the map to plan on (newest snapshot)", true)
      .output<Path>("path", "waypoints start..goal when Success; status, detail and goal_id always")
      .output<Metrics>("report", "success, status, planning_ms, path_length, vertices, iterations, solution_cost")
      .param(ParamSpec::real("collision_radius", 0.4).range(0.0, 100.0).in("m").describe(
          "a state is valid when its ESDF distance exceeds this"))
      .param(ParamSpec::reals("bounds", {}).make_optional().with_length(6).in("m").describe(
          "planning box [xmin, ymin, zmin, xmax, ymax, zmax], intersected with the map's bounds"))
      .param(ParamSpec::reals("start", {}).make_optional().with_length(3).in("m").describe(
          "start position when no 'start' input is connected or has arrived"))
      .param(ParamSpec::real("time_limit", 5.0).range(1e-3, 3600.0).in("s").describe(
          "wall-clock budget per request (the paper: 5 s)"))
      .param(ParamSpec::integer("max_iterations", 0).range(0, 1e9).describe(
          "iteration budget per request (0 = none); when it ends the search first, results are "
          "reproducible independently of CPU speed"))
      .param(ParamSpec::boolean("stop_at_first_solution", false).describe("end at the first exact solution"))
      .param(ParamSpec::boolean("simplify", true).describe("OMPL PathSimplifier: reduceVertices, shortcutPath"))
      .param(ParamSpec::real("range", 0.0).range(0.0, 1e3).in("m").describe(
          "longest tree edge; 0 = OMPL's default (a fraction of the bounds' extent)"))
      .param(ParamSpec::real("goal_bias", 0.05).range(0.0, 1.0).describe("probability of sampling the goal"))
      .param(ParamSpec::real("check_step", 0.0).range(0.0, 10.0).in("m").describe(
          "distance between checked points along segments; 0 = half the map resolution"))
      .checked_by([](const Params& p, PortTypes& t) {
        if (p.has("bounds")) {
          const auto& v = p.get<std::vector<double>>("bounds");
          if (!(v[0] < v[3] && v[1] < v[4] && v[2] < v[5]))
            throw ParamError("bounds", "expected [xmin, ymin, zmin, xmax, ymax, zmax] with min < max on every axis");
        }
        if (!p.has("start") && t.inputs.count("start") == 0)
          throw ParamError("start", "plan.rrt_star needs a start: connect input 'start' or set parameter 'start'");
      });
}

}  // namespace augplan::rrt
