// augplan trajectory library — the contract the online planner (plan.local_explorer) relies on.
//
// Implemented in plugins/trajectory (augplan_trajectory_lib). World frame, metres, seconds.
// Everything here is deterministic and thread-compatible (no shared mutable state).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "augplan/map_query.hpp"
#include "augplan/messages.hpp"

namespace augplan::trajectory {

/// Weights and limits of the Oleynikova et al. (IROS 2016, "Continuous-time trajectory
/// optimization for online UAV replanning") cost J = w_d J_smooth + w_c J_collision [+ w_g J_goal].
struct LocoOptions {
  int derivative_to_minimize = 4;   // 4 = snap
  double w_smooth = 0.1;            // w_d
  double w_collision = 10.0;        // w_c
  double w_goal = 0.0;              // soft goal term weight (0: the end point is fixed)
  double collision_radius = 0.5;    // m, robot radius r
  double potential_margin = 0.5;    // m; potential epsilon = collision_radius + potential_margin
  double sample_dt = 0.1;           // s, collision-cost integration step
  int max_iterations = 100;         // quasi-Newton iterations
  double v_max = 1.0;               // m/s, for segment times
  double a_max = 1.0;               // m/s^2, for segment times
  bool unknown_is_occupied = true;  // where distance() has no answer, cost as in collision
};

/// Start state and intermediate goal of a short local plan. The goal is reached at rest.
struct LocalPlanRequest {
  Eigen::Vector3d start_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d start_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d start_acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal_position = Eigen::Vector3d::Zero();
  int num_segments = 3;  // the reference implementation uses 3 for local plans
};

struct LocalPlanResult {
  PlanStatus status = PlanStatus::Failed;
  std::vector<PolynomialSegment> segments;  // 3 x (degree + 1) coefficients, local time per segment
  double cost_before = 0.0;                 // J of the initial (minimum-snap) trajectory
  double cost_after = 0.0;                  // J after optimisation
  int iterations = 0;
  std::string detail;
};

/// Builds a minimum-derivative trajectory from the start state to the goal through
/// `num_segments - 1` evenly spaced straight-line waypoints, then optimises its free derivatives
/// with loco against `map`. Returns InCollision when the optimised trajectory still violates the
/// collision radius (checked with check_trajectory), Success otherwise. Never throws for
/// expected failures.
LocalPlanResult plan_local_trajectory(const MapQuery& map, const LocalPlanRequest& request,
                                      const LocoOptions& options);

/// Result of sampling a trajectory against a map.
struct TrajectoryCheck {
  bool collision_free = true;
  double min_distance = 0.0;      // m, smallest map distance seen (-inf-like lowest where unknown)
  double first_violation = -1.0;  // s since trajectory start of the first sample closer than the
                                  // radius (or unknown when unknown_is_occupied); -1 if none
  bool hit_unknown = false;       // a sample fell in space without distance information
};

/// Samples positions every `dt` seconds (and at the end) and checks the map distance against
/// `radius`. Unknown space (no distance) is a violation when `unknown_is_occupied`.
TrajectoryCheck check_trajectory(const MapQuery& map, const std::vector<PolynomialSegment>& segments,
                                 double radius, bool unknown_is_occupied, double dt = 0.05);

}  // namespace augplan::trajectory
