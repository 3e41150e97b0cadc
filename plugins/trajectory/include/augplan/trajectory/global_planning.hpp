// augplan trajectory library — smoothing a global geometric path (e.g. from RRT*) into a
// trajectory: Richter et al. with waypoint insertion, or loco on the whole path.
// World frame, metres, seconds. Deterministic; never throws for expected failures.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "augplan/map_query.hpp"
#include "augplan/messages.hpp"
#include "augplan/trajectory/segment_times.hpp"

namespace augplan::trajectory {

struct RichterOptions {
  int derivative = 4;  // minimised derivative (4 = snap); degree 2 * derivative + 1
  double v_max = 1.0;  // m/s
  double a_max = 1.0;  // m/s^2
  TimeHeuristic time_heuristic = TimeHeuristic::Ramp;
  bool respect_limits = true;  // stretch segment times until the exact maxima are within limits
  double collision_radius = 0.5;  // m
  double check_dt = 0.05;         // s, collision-check sampling step
  int max_insertions = 10;        // midpoints inserted into colliding segments, at most
  bool unknown_is_occupied = true;
};

struct LocoPathOptions {
  double w_smooth = 0.1;
  double w_collision = 10.0;
  double w_goal = 0.0;  // > 0: the end position is free and pulled to the path's last waypoint
  double potential_margin = 0.5;  // m; epsilon = collision_radius + margin
  double sample_dt = 0.1;         // s
  int max_iterations = 100;       // L-BFGS cost evaluations
};

struct PathTrajectory {
  PlanStatus status = PlanStatus::Failed;
  std::string detail;
  std::vector<PolynomialSegment> segments;
  std::vector<Eigen::Vector3d> waypoints;  // the vertices used (after insertions)
  int insertions = 0;
  double cost = 0.0;  // smoothness cost of the result (integral of the squared derivative)
  double max_speed = 0.0, max_acceleration = 0.0;  // exact, of the returned segments
  // loco only:
  double cost_before = 0.0, cost_after = 0.0;  // J = w_d J_s + w_c J_c + w_g J_g
  int iterations = 0;
};

/// Richter et al.: rest-to-rest through `waypoints` (consecutive duplicates dropped), segment
/// times from the heuristic (then stretched to the limits), checked against `map` when given;
/// a colliding segment gets its midpoint inserted and everything is re-solved. InCollision
/// when the insertions run out.
PathTrajectory plan_richter(const std::vector<Eigen::Vector3d>& waypoints, const RichterOptions& options,
                            const MapQuery* map);

/// loco on a whole path (the paper's global smoothing): the Richter solution (no insertions)
/// is the seed; every free derivative of every interior vertex, positions included, is then
/// optimised against `map`; start and end stay fixed. Finally stretched to the limits and
/// checked like plan_richter (no insertions).
PathTrajectory plan_loco_path(const std::vector<Eigen::Vector3d>& waypoints, const RichterOptions& options,
                              const LocoPathOptions& loco, const MapQuery& map);

}  // namespace augplan::trajectory
