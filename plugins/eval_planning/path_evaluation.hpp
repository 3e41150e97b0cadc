// augplan eval_planning — judging one planning trial: reached the goal? in collision with the map
// or the ground-truth world? how long compared to the straight line?
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "augplan/map_query.hpp"
#include "augplan/messages.hpp"
#include "augplan/world_model.hpp"

namespace augplan::eval_planning {

/// A judged curve: positions (world frame, m) with their times (s; trajectory time, flown
/// time, or for a bare geometric path the distance along it). Same sizes.
struct TimedPoints {
  std::vector<double> t;
  std::vector<Eigen::Vector3d> p;
};

/// Samples `traj` at t = 0, dt, 2 dt, ... and always at its end (times relative to t_start).
TimedPoints sample_trajectory(const Trajectory& traj, double dt);
/// A polyline's vertices, t = distance along it.
TimedPoints from_path(const std::vector<Eigen::Vector3d>& waypoints);

double polyline_length(const std::vector<Eigen::Vector3d>& p);

/// The map's distance at p where the map has a state there (nullopt: unknown or no distance).
std::optional<double> known_map_distance(const MapQuery& map, const Eigen::Vector3d& p);

struct PlanningEvalParams {
  double collision_radius = 0.4;  // m; in collision when the distance is <= this
  double goal_tolerance = 1.0;    // m; reached when the last point is within this of the goal
  /// m between collision checks along each segment of the curve; 0 = half the map resolution
  /// (or 0.05 m without a map). Checks include every vertex.
  double check_step = 0.0;
};

struct PlanningEvalResult {
  bool reached = false;          // last point within goal_tolerance of the goal (inclusive)
  double final_distance = 0.0;   // m, last point to the goal
  double path_length = 0.0;      // m, along the curve
  double straight_line = 0.0;    // m, start to goal
  double relative_length = 0.0;  // path_length / straight_line (0 when straight_line is 0)
  double duration = 0.0;         // s, t.back() - t.front()
  /// Against the map: a checked point collides when its voxel is unknown or occupied, it has no
  /// distance, or its distance <= radius (the planner's validity rule). nullopt without a map.
  std::optional<bool> collision_map;
  std::optional<double> min_clearance_map;  // m, smallest known map distance along the curve
  std::optional<bool> collision_world;      // signed distance <= radius somewhere
  std::optional<double> min_clearance_world;
  /// With a world: where the curve came closest to it, the evidence behind a collision - which
  /// kind of surface it was, and whether the map knew it there.
  struct Closest {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();  // the curve's point (world frame, m)
    double t = 0.0;                                   // its time on the curve
    /// The nearest surface's material: the nearest hit of rays down the distance gradient and
    /// toward the 26 voxel neighbours (None when none hit within twice the clearance).
    Material material = Material::None;
    std::optional<double> map_distance;  // m, the map's known distance there (nullopt: unknown / no map)
  };
  std::optional<Closest> closest_world;
  /// Paper (Sec. V-B): a trial succeeds when the goal is reached without collision in the map
  /// or the ground truth (the collision checks that were available). `map_collision_fails`
  /// false: only the ground truth counts (the map's collisions are reported, not failed).
  bool success(bool map_collision_fails = true) const {
    return reached && !(map_collision_fails && collision_map.value_or(false)) && !collision_world.value_or(false);
  }
};

/// Judges `curve` (non-empty) from `start` to `goal`. `map` and `world` may be null.
PlanningEvalResult evaluate_curve(const TimedPoints& curve, const Eigen::Vector3d& start,
                                  const Eigen::Vector3d& goal, const MapQuery* map, const WorldModel* world,
                                  const PlanningEvalParams& options);

}  // namespace augplan::eval_planning
