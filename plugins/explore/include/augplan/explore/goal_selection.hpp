// augplan explore — intermediate goal selection for the online planner (plan.local_explorer).
//
// Next-best-view style with the goal in the reward (cf. Oleynikova et al., "Safe local
// exploration for replanning in cluttered unknown environments for micro-aerial vehicles",
// RA-L 2018, intermediate goal selection; Bircher et al., "Receding horizon next-best-view
// planner", ICRA 2016): candidates are sampled in known free space around the vehicle and scored
// by progress toward the goal, expected information gain and clearance. World frame, metres,
// radians. Deterministic for a given Rng state.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "augplan/explore/cost_to_go.hpp"
#include "augplan/map_query.hpp"
#include "augplan/rng.hpp"

namespace augplan::explore {

struct GoalSelectionOptions {
  double horizon = 2.0;            // m, farthest candidate from the vehicle
  double min_step = 0.5;           // m, nearest random/direction candidate
  int n_random = 24;               // random candidates per selection (from the Rng)
  int n_directions = 8;            // evenly spaced horizontal directions at the horizon
  double max_climb = 0.5;          // m, largest |dz| of a random candidate
  double collision_radius = 0.5;   // m; a candidate needs map distance above this
  double w_progress = 1.0;         // score per metre of progress toward the goal
  double w_gain = 1.0;             // score per unit of gain (fraction of unobserved view samples)
  double w_clearance = 0.5;        // score penalty at zero clearance, linear up to clearance_target
  double clearance_target = 1.0;   // m; from this distance to obstacles on, no penalty
  double sensor_range = 3.0;       // m, length of the gain rays
  double hfov = 1.2112585;         // rad, horizontal field of view of the gain frustum (69.4 deg)
  double vfov = 0.7504915;         // rad, vertical field of view (43 deg)
  double camera_pitch = 0.0;       // rad, positive = looking down
  int rays_h = 7;                  // gain rays across the horizontal field of view
  int rays_v = 3;                  // gain rays across the vertical field of view
  double ray_step = 0.0;           // m between samples along a gain ray; 0 = 2 map voxels
  double w_visited = 1.0;          // score penalty for a candidate on the recent trail (see Guidance)
  double visited_radius = 0.75;    // m, length scale of the visited penalty
};

/// What select_goals may use beyond the map. All optional.
struct Guidance {
  /// Optimistic cost-to-go: progress is measured along it instead of the straight line, and
  /// points `horizon`, `horizon / 2` and `horizon / 4` down its path are candidates (kind Path).
  const CostToGo* cost_to_go = nullptr;
  /// Recent positions of the vehicle: a candidate c pays
  ///   w_visited * max_k exp(-|c - trail_k|^2 / (2 visited_radius^2))
  /// (a tabu / visited-cell penalty, cf. the "coverage" memories of Balch & Arkin, "Avoiding the
  /// past: a simple but effective strategy for reactive navigation", ICRA 1993).
  const std::vector<Eigen::Vector3d>* trail = nullptr;
  double gain_scale = 1.0;  // multiplies w_gain (the explorer raises it when stuck)
};

enum class CandidateKind { Goal, Direct, Path, Direction, Random };
const char* to_string(CandidateKind k);

/// One scored intermediate goal. `yaw` is the heading the vehicle will have on arrival (yaw
/// follows the velocity: the direction from the vehicle to the candidate).
struct Candidate {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  CandidateKind kind = CandidateKind::Random;
  double yaw = 0.0;        // rad
  double progress = 0.0;   // m, |vehicle - goal| - |candidate - goal| (or along the cost-to-go)
  double visited = 0.0;    // [0, 1], closeness to the recent trail (before w_visited)
  double gain = 0.0;       // [0, 1], fraction of view samples that are unobserved
  double clearance = 0.0;  // m, map distance at the candidate
  double score = 0.0;
};

struct Selection {
  /// Valid candidates, best first. When the goal is known free, within the horizon and
  /// reachable in a straight line, it comes first whatever its score.
  std::vector<Candidate> ranked;
  int n_sampled = 0;  // candidates generated (valid or not)
};

/// What a ray sample sees, from MapQuery::observed_state: map.tsdf marks unobserved space near the
/// robot as (hallucinated) occupied in state(), but observed_state() reports it Unknown.
enum class Observation { Free, Obstacle, Unobserved };
Observation observe(const MapQuery& map, const Eigen::Vector3d& p_world);

/// Fraction of samples along rays of the view frustum at `position` with heading `yaw` that are
/// unobserved, up to the first real obstacle or `sensor_range`. In [0, 1].
double information_gain(const MapQuery& map, const Eigen::Vector3d& position, double yaw,
                        const GoalSelectionOptions& options);

/// True when every point of the segment a-b, sampled at half the map resolution, is known free
/// with map distance above `radius`.
bool segment_free(const MapQuery& map, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius);

/// Samples candidates around `position` (the goal, the direct step toward it, `n_directions`
/// directions, `n_random` random points from `rng`), keeps those in known free space with
/// clearance above the collision radius and a straight free line from the vehicle, scores them:
///   score = w_progress * progress + w_gain * gain
///           - w_clearance * max(0, 1 - clearance / clearance_target)
/// and returns them best first (ties broken by sampling order, so results are deterministic).
/// With `guidance`, progress = cost_to_go(vehicle) - cost_to_go(candidate) (a candidate without
/// a cost-to-go gets progress -horizon), the visited penalty is subtracted and w_gain is scaled.
Selection select_goals(const MapQuery& map, const Eigen::Vector3d& position, const Eigen::Vector3d& goal,
                       const GoalSelectionOptions& options, Rng& rng, const Guidance& guidance = {});

}  // namespace augplan::explore
