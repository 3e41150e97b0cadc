// augplan rrt — RRT* (Karaman & Frazzoli 2011, via OMPL) in R^3 over a MapQuery.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "augplan/map_query.hpp"
#include "augplan/messages.hpp"

namespace augplan::rrt {

/// Planner settings. Lengths in metres, times in seconds (wall clock).
struct RrtStarOptions {
  double collision_radius = 0.4;                // m; valid states have ESDF distance > this
  std::optional<Eigen::AlignedBox3d> bounds;    // narrows the map's bounds
  double time_limit = 5.0;                      // s, wall clock (the paper's limit)
  /// RRT* iterations (samples) after which the search ends; 0 = no limit. When this ends the
  /// search before time_limit does, the result depends only on the seed, not on CPU speed.
  std::int64_t max_iterations = 0;
  bool stop_at_first_solution = false;          // end at the first exact solution
  bool simplify = true;                         // OMPL PathSimplifier: reduceVertices + shortcut
  double range = 0.0;                           // m, longest tree edge; 0 = OMPL's default
  double goal_bias = 0.05;                      // probability of sampling the goal
  double check_step = 0.0;                      // m between segment checks; 0 = resolution / 2
  std::uint64_t seed = 0;                       // every random draw that decides the path
};

/// Why the search ended.
enum class Termination { None, TimeLimit, Iterations, FirstSolution };
const char* to_string(Termination t);

struct RrtStarResult {
  PlanStatus status = PlanStatus::Failed;
  std::string detail;                       // why, for anything but Success
  std::vector<Eigen::Vector3d> waypoints;   // start ... goal; empty unless Success
  double planning_s = 0.0;                  // wall clock of the whole request
  std::int64_t iterations = 0;              // RRT* iterations run
  std::int64_t tree_vertices = 0;           // vertices of the final tree
  double solution_cost = 0.0;               // length of RRT*'s path before simplification (m)
  std::int64_t raw_waypoints = 0;           // waypoints before simplification
  double path_length = 0.0;                 // length of `waypoints` (m)
  Termination termination = Termination::None;
};

/// Plans from `start` to `goal` on `map`. Expected failures come back as a status (StartInvalid,
/// GoalInvalid, NoPath, Timeout), never as an exception. Every returned waypoint and segment
/// has been re-checked with MapValidity at the same radius and step.
///
/// Reproducibility: the sampler, the goal bias and the path simplifier draw from OMPL RNGs that
/// are re-seeded from `options.seed` on every call, so the same map, inputs, options and seed
/// give the same path in any process — provided the search ends by max_iterations or the first
/// solution, not by the wall-clock time_limit. (OMPL's global ompl::RNG::setSeed is not used: it
/// only takes effect before the first RNG of the process exists, and it would make a stage's
/// numbers depend on what else ran before it. The only RNG not re-seeded, the pivot choice of
/// OMPL's GNAT nearest-neighbour structure, changes its layout but not the exact answers.)
/// Thread-safe: concurrent calls share no state (OMPL's log handler is process-wide).
RrtStarResult plan_rrt_star(const MapQuery& map, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                            const RrtStarOptions& options);

/// Routes OMPL's console messages to spdlog (OMPL debug/info -> debug, warnings -> warn, errors ->
/// error) once per process; called by plan_rrt_star.
void route_ompl_messages();

}  // namespace augplan::rrt
