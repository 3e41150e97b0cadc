// plan_richter() / plan_loco_path(): path smoothing with insertion or loco (global_planning.hpp).
#include "augplan/trajectory/global_planning.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

#include "augplan/trajectory/extrema.hpp"
#include "augplan/trajectory/local_planning.hpp"
#include "augplan/trajectory/loco.hpp"
#include "augplan/trajectory/min_derivative.hpp"
#include "augplan/trajectory/polynomial.hpp"

namespace augplan::trajectory {
namespace {

std::vector<Eigen::Vector3d> distinct(const std::vector<Eigen::Vector3d>& w) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : w)
    if (out.empty() || (p - out.back()).norm() > 1e-9) out.push_back(p);
  return out;
}

std::vector<Vertex> rest_to_rest(const std::vector<Eigen::Vector3d>& w, int nd) {
  std::vector<Vertex> v;
  v.push_back(Vertex::rest(w.front(), nd));
  for (std::size_t i = 1; i + 1 < w.size(); ++i) v.push_back(Vertex::waypoint(w[i]));
  v.push_back(Vertex::rest(w.back(), nd));
  return v;
}

/// Segment times from the heuristic, stretched once so that the solution meets the limits
/// (rest to rest with only positions fixed, the optimum for k T is the optimum for T flown k
/// times slower, so one re-solve is exact).
MinDerivativeProblem timed_problem(const std::vector<Vertex>& vertices, const std::vector<Eigen::Vector3d>& w,
                                   const RichterOptions& o, MinDerivativeSolution& solution) {
  const PolynomialOptions poly = PolynomialOptions::minimizing(o.derivative);
  std::vector<double> times = estimate_segment_times(w, o.v_max, o.a_max, o.time_heuristic);
  solution = solve_min_derivative(vertices, times, poly);
  if (o.respect_limits) {
    const double k = time_scale_for_limits(solution.segments, o.v_max, o.a_max);
    if (k > 1.0) {
      for (double& t : times) t *= k * (1.0 + 1e-9);
      solution = solve_min_derivative(vertices, times, poly);
    }
  }
  return MinDerivativeProblem(vertices, times, poly);
}

int segment_at(const std::vector<PolynomialSegment>& segments, double t) {
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (t <= segments[i].duration) return static_cast<int>(i);
    t -= segments[i].duration;
  }
  return static_cast<int>(segments.size()) - 1;
}

std::string violation_text(const TrajectoryCheck& c, bool unknown_is_occupied) {
  const bool unknown = c.hit_unknown && unknown_is_occupied && !std::isfinite(c.min_distance);
  return std::string(unknown ? "enters unknown space" : "closer than the collision radius to an obstacle") +
         " at t = " + std::to_string(c.first_violation) + " s";
}

void finish(PathTrajectory& r) {
  r.max_speed = max_magnitude(r.segments, 1).value;
  r.max_acceleration = max_magnitude(r.segments, 2).value;
}

std::string check_options(const RichterOptions& o) {
  if (!(o.v_max > 0.0) || !(o.a_max > 0.0)) return "v_max and a_max must be positive";
  if (!(o.check_dt > 0.0)) return "check_dt must be positive";
  if (o.derivative < 1 || o.derivative > 6) return "derivative must be in [1, 6]";
  return {};
}

// Checks the options and the path (at least two distinct waypoints, kept in r.waypoints);
// false with r.status / r.detail set when planning cannot start.
bool prepare(const std::vector<Eigen::Vector3d>& input, const RichterOptions& o, PathTrajectory& r) {
  if (const std::string bad = check_options(o); !bad.empty()) {
    r.detail = bad;
    return false;
  }
  r.waypoints = distinct(input);
  if (r.waypoints.size() < 2) {
    r.status = PlanStatus::NoPath;
    r.detail = "the path needs at least two distinct waypoints";
    r.waypoints.clear();
    return false;
  }
  return true;
}

}  // namespace

PathTrajectory plan_richter(const std::vector<Eigen::Vector3d>& input, const RichterOptions& o, const MapQuery* map) {
  PathTrajectory r;
  if (!prepare(input, o, r)) return r;
  try {
    const int nd = PolynomialOptions::minimizing(o.derivative).derivatives_per_vertex();
    for (;;) {
      MinDerivativeSolution s;
      timed_problem(rest_to_rest(r.waypoints, nd), r.waypoints, o, s);
      r.segments = std::move(s.segments);
      r.cost = s.cost;
      if (!map) {
        r.status = PlanStatus::Success;
        r.detail = "not checked (no map)";
        break;
      }
      const TrajectoryCheck c = check_trajectory(*map, r.segments, o.collision_radius, o.unknown_is_occupied, o.check_dt);
      if (c.collision_free) {
        r.status = PlanStatus::Success;
        r.detail = r.insertions ? std::to_string(r.insertions) + " waypoint(s) inserted" : "";
        break;
      }
      if (r.insertions >= o.max_insertions) {
        r.status = PlanStatus::InCollision;
        r.detail = violation_text(c, o.unknown_is_occupied) + " after " + std::to_string(r.insertions) + " insertion(s)";
        break;
      }
      // Richter et al. Sec. 4: split the offending segment at its midpoint and re-solve.
      const int i = segment_at(r.segments, c.first_violation);
      r.waypoints.insert(r.waypoints.begin() + i + 1, 0.5 * (r.waypoints[i] + r.waypoints[i + 1]));
      ++r.insertions;
    }
    finish(r);
  } catch (const std::exception& e) {
    r.status = PlanStatus::Failed;
    r.detail = e.what();
    r.segments.clear();
  }
  return r;
}

PathTrajectory plan_loco_path(const std::vector<Eigen::Vector3d>& input, const RichterOptions& o,
                              const LocoPathOptions& l, const MapQuery& map) {
  PathTrajectory r;
  if (!prepare(input, o, r)) return r;
  try {
    const int nd = PolynomialOptions::minimizing(o.derivative).derivatives_per_vertex();
    const std::vector<Vertex> seed_vertices = rest_to_rest(r.waypoints, nd);
    MinDerivativeSolution seed;
    const MinDerivativeProblem seed_problem = timed_problem(seed_vertices, r.waypoints, o, seed);
    std::vector<Vertex> vertices = seed_vertices;
    for (std::size_t i = 1; i + 1 < vertices.size(); ++i) vertices[i].fixed.clear();
    if (l.w_goal > 0.0) vertices.back().fixed.erase(0);
    const MinDerivativeProblem problem(vertices, seed_problem.times(), seed_problem.options());

    LocoCostOptions c;
    c.w_smooth = l.w_smooth;
    c.w_collision = l.w_collision;
    c.w_goal = l.w_goal;
    c.epsilon = o.collision_radius + l.potential_margin;
    c.sample_dt = l.sample_dt;
    c.unknown_is_occupied = o.unknown_is_occupied;
    if (l.w_goal > 0.0) c.goal = r.waypoints.back();
    const LocoResult opt =
        optimize_loco(problem, map, c, problem.free_from(seed_problem.vertex_derivatives(seed.free)), l.max_iterations);
    r.cost_before = opt.before.total;
    r.cost_after = opt.after.total;
    r.iterations = opt.evaluations;
    r.segments = problem.segments(opt.free);
    r.cost = problem.cost(opt.free);
    // Flying the same shape k times more slowly only lowers speed and acceleration; the
    // smoothness cost scales with k^(1 - 2r).
    if (o.respect_limits) {
      const double k = time_scale_for_limits(r.segments, o.v_max, o.a_max);
      if (k > 1.0) {
        r.segments = stretch_time(r.segments, k * (1.0 + 1e-9));
        r.cost *= std::pow(k, 1 - 2 * o.derivative);
      }
    }
    const TrajectoryCheck chk = check_trajectory(map, r.segments, o.collision_radius, o.unknown_is_occupied, o.check_dt);
    if (!opt.ok) {
      r.status = PlanStatus::Failed;
      r.detail = opt.message;
    } else if (!chk.collision_free) {
      r.status = PlanStatus::InCollision;
      r.detail = violation_text(chk, o.unknown_is_occupied);
    } else {
      r.status = PlanStatus::Success;
      r.detail = "loco: " + opt.message;
    }
    for (int i = 0; i + 1 < static_cast<int>(r.segments.size()); ++i) r.waypoints[i + 1] = evaluate(r.segments[i], r.segments[i].duration);
    if (l.w_goal > 0.0) r.waypoints.back() = evaluate(r.segments.back(), r.segments.back().duration);
    finish(r);
  } catch (const std::exception& e) {
    r.status = PlanStatus::Failed;
    r.detail = e.what();
    r.segments.clear();
  }
  return r;
}

}  // namespace augplan::trajectory
