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

/// Shortest time to cover `distance` on a line, starting at speed `u` (>= 0, toward the goal) and
/// ending at rest, with |v| <= v_max and |a| <= a_max: accelerate, cruise, brake (a trapezoid, or a
/// triangle when the distance is short). A move already too fast to stop in `distance` gets the
/// time of braking over it at constant deceleration.
double ramp_time_from(double distance, double u, double v_max, double a_max) {
  u = std::clamp(u, 0.0, v_max);
  const double brake = u * u / (2.0 * a_max);
  if (brake >= distance) return u > 0.0 ? 2.0 * distance / u : 0.0;
  const double up = (v_max * v_max - u * u) / (2.0 * a_max), down = v_max * v_max / (2.0 * a_max);
  if (up + down <= distance) return (v_max - u) / a_max + v_max / a_max + (distance - up - down) / v_max;
  const double peak = std::sqrt((2.0 * a_max * distance + u * u) / 2.0);
  return (peak - u) / a_max + peak / a_max;
}

/// Distance covered after time t on the profile of ramp_time_from (same arguments; t in [0, total]).
double ramp_distance_at(double t, double distance, double u, double v_max, double a_max) {
  u = std::clamp(u, 0.0, v_max);
  const double total = ramp_time_from(distance, u, v_max, a_max);
  if (total <= 0.0) return distance;
  t = std::clamp(t, 0.0, total);
  if (u * u / (2.0 * a_max) >= distance) {  // braking all the way at constant deceleration
    const double d = u / total;
    return u * t - 0.5 * d * t * t;
  }
  const double up = (v_max * v_max - u * u) / (2.0 * a_max), down = v_max * v_max / (2.0 * a_max);
  const double peak = up + down <= distance ? v_max : std::sqrt((2.0 * a_max * distance + u * u) / 2.0);
  const double t_up = (peak - u) / a_max, t_down = peak / a_max, t_cruise = total - t_up - t_down;
  if (t <= t_up) return u * t + 0.5 * a_max * t * t;
  const double s_up = u * t_up + 0.5 * a_max * t_up * t_up;
  if (t <= t_up + t_cruise) return s_up + peak * (t - t_up);
  const double r = total - t;  // time left: the braking leg is symmetric in time
  return distance - 0.5 * a_max * r * r;
}

/// Max over the trajectory of speed / v_max and sqrt(acceleration / a_max): the factor by which
/// stretching every segment time (speed ~ 1/k, acceleration ~ 1/k^2) puts the larger one at its limit.
double limit_ratio(const std::vector<PolynomialSegment>& segments, double v_max, double a_max) {
  const double v = max_magnitude(segments, 1).value, a = max_magnitude(segments, 2).value;
  return std::max(v / v_max, std::sqrt(a / a_max));
}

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
    // Equal pieces; the whole move is timed as one velocity ramp from the start speed toward the
    // goal (per-piece rest-to-rest ramps would be far too slow; a ramp from rest ignores that a
    // re-planning vehicle is already moving), then the times are scaled so that the seed's peak
    // speed or acceleration sits at its limit: stretched when above, shrunk when well below (a
    // polynomial's peak speed is about twice its mean, so the ramp time alone flies at half v_max).
    const double length = (p1 - p0).norm();
    const double u = length > 1e-9 ? std::max(0.0, request.start_velocity.dot(p1 - p0) / length) : 0.0;
    const double total = ramp_time_from(length, u, options.v_max, options.a_max);
    std::vector<double> times(n, std::max(0.1, total / n));

    std::vector<Vertex> seed_vertices, loco_vertices;
    seed_vertices.push_back(Vertex::state(p0, request.start_velocity, request.start_acceleration, nd, true));
    // Interior seed points where the ramp profile is at the piece boundaries (equal times): equal
    // spacing would ask a moving vehicle for a constant mean speed per piece and a stop within
    // the last one, and the acceleration limit would then stretch the whole move.
    for (int k = 1; k < n; ++k) {
      const double f = length > 1e-9 ? ramp_distance_at(total * k / n, length, u, options.v_max, options.a_max) / length
                                     : double(k) / n;
      seed_vertices.push_back(Vertex::waypoint(p0 + (p1 - p0) * f));
    }
    Vertex end = Vertex::rest(p1, nd);
    const bool soft_goal = options.w_goal > 0.0;
    if (soft_goal) end.fixed.erase(0);  // the goal term pulls the free end point
    loco_vertices = seed_vertices;
    for (int k = 1; k < n; ++k) loco_vertices[k].fixed.clear();  // interior positions optimised too
    seed_vertices.push_back(Vertex::rest(p1, nd));
    loco_vertices.push_back(end);

    MinDerivativeSolution seed;
    for (int round = 0; round < 6; ++round) {
      seed = solve_min_derivative(seed_vertices, times, poly);
      // The start state is fixed, so scaling is not exact: iterate. Shrinking is allowed only in
      // the first rounds, so that the last rounds can only bring the seed within the limits.
      // Limits no lower than the start state's own speed and acceleration: stretching cannot
      // change those, and a vehicle braking at a_max would otherwise stretch every round.
      const double k = limit_ratio(seed.segments, std::max(options.v_max, 1.02 * request.start_velocity.norm()),
                                   std::max(options.a_max, 1.02 * request.start_acceleration.norm()));
      if (k > 1.0 + 1e-6) {
        for (double& t : times) t *= k * 1.02;
      } else if (k < 0.9 && round < 3) {
        for (double& t : times) t = std::max(0.1, t * std::max(0.5, k * 1.05));
      } else {
        break;
      }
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
