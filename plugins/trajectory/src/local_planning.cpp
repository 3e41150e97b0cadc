// plan_local_trajectory(): straight-line minimum-snap seed, then loco (contract in local_planning.hpp).
#include "augplan/trajectory/local_planning.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

#include "augplan/trajectory/extrema.hpp"
#include "augplan/trajectory/loco.hpp"
#include "augplan/trajectory/min_derivative.hpp"
#include "augplan/trajectory/segment_times.hpp"

namespace augplan::trajectory {
namespace {

std::string check_options(const LocalPlanRequest& q, const LocoOptions& o) {
  if (q.num_segments < 1 || q.num_segments > 50) return "num_segments must be in [1, 50]";
  if (!(o.v_max > 0.0) || !(o.a_max > 0.0)) return "v_max and a_max must be positive";
  if (!(o.sample_dt > 0.0)) return "sample_dt must be positive";
  if (!(o.collision_radius >= 0.0) || !(o.potential_margin > 0.0))
    return "collision_radius must be >= 0 and potential_margin > 0";
  if (o.w_smooth < 0.0 || o.w_collision < 0.0 || o.w_goal < 0.0) return "weights must be >= 0";
  if (!q.start_position.allFinite() || !q.start_velocity.allFinite() || !q.start_acceleration.allFinite() ||
      !q.goal_position.allFinite())
    return "start state and goal must be finite";
  return {};
}

}  // namespace

LocalPlanResult plan_local_trajectory(const MapQuery& map, const LocalPlanRequest& request,
                                      const LocoOptions& options) {
  LocalPlanResult result;
  if (const std::string bad = check_options(request, options); !bad.empty()) {
    result.detail = bad;
    return result;
  }
  try {
    const PolynomialOptions poly = PolynomialOptions::minimizing(options.derivative_to_minimize);
    const int nd = poly.derivatives_per_vertex(), n = request.num_segments;
    const Eigen::Vector3d& p0 = request.start_position;
    const Eigen::Vector3d& p1 = request.goal_position;
    // Equal pieces; the whole move is timed as one velocity ramp (per-piece rest-to-rest ramps
    // would be far too slow), then stretched until the seed respects v_max / a_max.
    const double total = ramp_time((p1 - p0).norm(), options.v_max, options.a_max);
    std::vector<double> times(n, std::max(0.1, total / n));

    std::vector<Vertex> seed_vertices, loco_vertices;
    seed_vertices.push_back(Vertex::state(p0, request.start_velocity, request.start_acceleration, nd, true));
    for (int k = 1; k < n; ++k) seed_vertices.push_back(Vertex::waypoint(p0 + (p1 - p0) * (double(k) / n)));
    Vertex end = Vertex::rest(p1, nd);
    const bool soft_goal = options.w_goal > 0.0;
    if (soft_goal) end.fixed.erase(0);  // the goal term pulls the free end point
    loco_vertices = seed_vertices;
    for (int k = 1; k < n; ++k) loco_vertices[k].fixed.clear();  // interior positions optimised too
    seed_vertices.push_back(Vertex::rest(p1, nd));
    loco_vertices.push_back(end);

    MinDerivativeSolution seed;
    for (int round = 0; round < 3; ++round) {
      seed = solve_min_derivative(seed_vertices, times, poly);
      const double k = time_scale_for_limits(seed.segments, options.v_max, options.a_max);
      if (k <= 1.0 + 1e-6) break;
      for (double& t : times) t *= k * 1.02;
    }
    const MinDerivativeProblem seed_problem(seed_vertices, times, poly);
    const MinDerivativeProblem problem(loco_vertices, times, poly);
    const Eigen::MatrixXd initial = problem.free_from(seed_problem.vertex_derivatives(seed.free));

    LocoCostOptions cost;
    cost.w_smooth = options.w_smooth;
    cost.w_collision = options.w_collision;
    cost.w_goal = options.w_goal;
    cost.epsilon = options.collision_radius + options.potential_margin;
    cost.sample_dt = options.sample_dt;
    cost.unknown_is_occupied = options.unknown_is_occupied;
    if (soft_goal) cost.goal = p1;
    const LocoResult opt = optimize_loco(problem, map, cost, initial, options.max_iterations);

    result.segments = problem.segments(opt.free);
    result.cost_before = opt.before.total;
    result.cost_after = opt.after.total;
    result.iterations = opt.evaluations;
    const TrajectoryCheck check = check_trajectory(map, result.segments, options.collision_radius,
                                                   options.unknown_is_occupied, std::min(0.05, options.sample_dt));
    if (!opt.ok) {
      result.status = PlanStatus::Failed;
      result.detail = opt.message;
    } else if (!check.collision_free) {
      result.status = PlanStatus::InCollision;
      result.detail = (check.hit_unknown && options.unknown_is_occupied ? "enters unknown space" : "too close to an obstacle") +
                      std::string(" at t = ") + std::to_string(check.first_violation) + " s";
    } else {
      result.status = PlanStatus::Success;
      result.detail = "loco: " + opt.message;
    }
  } catch (const std::exception& e) {
    result.status = PlanStatus::Failed;
    result.segments.clear();
    result.detail = e.what();
  }
  return result;
}

}  // namespace augplan::trajectory
