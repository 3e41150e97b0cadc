// augplan explore — the receding-horizon re-planning loop of plan.local_explorer, without the
// stage plumbing: goal selection, loco trajectories, collision checks and the fallback.
//
// World frame, metres, seconds (absolute simulated time for t_start). Deterministic for a given
// seed; one instance per vehicle, not thread-safe.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "augplan/explore/goal_selection.hpp"
#include "augplan/map_query.hpp"
#include "augplan/messages.hpp"
#include "augplan/rng.hpp"
#include "augplan/trajectory/local_planning.hpp"

namespace augplan::explore {

struct ExplorerOptions {
  GoalSelectionOptions selection;
  /// Loco weights and limits (v_max, a_max, collision_radius). Its collision_radius is the one
  /// radius of the whole planner: it replaces selection.collision_radius.
  trajectory::LocoOptions loco;
  int max_attempts = 4;          // loco plans tried per re-plan, best candidates first
  double goal_tolerance = 0.3;   // m; within this distance of the goal nothing is planned
  double check_dt = 0.05;        // s, sampling step of the collision checks
  /// Added to the collision radius in the hard checks (candidate clearance, trajectory and
  /// kept-trajectory checks), not in loco's cost or the optimistic cost-to-go: the ESDF of a
  /// voxel map is off by up to about half a voxel, so a plan that keeps exactly the radius in
  /// the map can come closer than the radius to the true surface.
  double safety_margin = 0.0;    // m
  /// Caution with uncertain surfaces (cautious_map.hpp): loco optimises each plan in a view
  /// where every surface with a Laplace scale b is k b nearer (k = this), which bends plans away
  /// from uncertain surfaces where there is room. A plan is sent when it passes the hard check
  /// in that view, or else in the map's own distances (ReplanResult::uncertain): candidates are
  /// tried in the same order as without caution, and no passage the map shows open is closed.
  /// Candidate selection, guidance and the kept-trajectory check use the map's distances.
  /// 0 = off (the map's distances throughout).
  double uncertainty_scales = 0.0;
  /// m/s, > 0 (with uncertainty_scales > 0): a plan that passes only in the map's own distances
  /// (uncertain) is planned again with this v_max and sent when that one passes too: the
  /// vehicle slows down near surfaces it is unsure of, so more frames see them before it passes
  /// and a surface that the map moves nearer is met at a lower speed. 0 = off (loco's v_max).
  double uncertain_v_max = 0.0;
  /// true: when the vehicle must brake (nothing safe to plan or keep) and the straight stop
  /// (stop_trajectory) comes within the radius in this map, the stop swerves: its rest point
  /// moves horizontally (sideways, or back for a harder stop) to where the map leaves the most
  /// room along the way
  /// (evasive_stop_trajectory); and a stop being flown is made again from the current state
  /// once the map says what is left of it is unsafe (a surface seen late). false: the straight
  /// stop, flown to rest whatever the map shows next.
  bool evasive_stop = false;
  /// Optimistic cost-to-go guidance (cost_to_go.hpp); its radius is loco.collision_radius.
  bool use_guidance = true;
  CostToGoOptions guidance;
  /// Stuck detector: when the vehicle has stayed within stuck_distance of where it was
  /// stuck_time ago, scoring switches to exploration: w_gain * stuck_gain_scale and the
  /// visited penalty (selection.w_visited) on the trail, until it moves on.
  double stuck_time = 8.0;         // s; 0 = never stuck
  double stuck_distance = 0.75;    // m
  double stuck_gain_scale = 3.0;
  double trail_spacing = 0.25;     // m between remembered trail points
  double trail_time = 60.0;        // s of trail remembered
  /// Heading command (ReplanResult::heading), for a vehicle whose yaw the planner sets: look
  /// along the planned velocity `heading_lookahead` ahead when moving faster than
  /// `heading_min_speed`; slower, look toward the chosen candidate, and when there is none (the
  /// camera sees no free space to go to, e.g. facing a wall) turn toward the guide's path or,
  /// facing it already, keep turning by `scan_step` per re-plan to look around.
  double heading_lookahead = 0.5;  // s
  double heading_min_speed = 0.25; // m/s
  double scan_step = 1.0;          // rad
};

/// Throws std::invalid_argument "<name>: why", <name> being the plan.local_explorer parameter
/// of the offending field (e.g. "horizon", "n_candidates" for selection.n_random).
void validate(const ExplorerOptions& options);

enum class ReplanOutcome {
  Planned,  // a new collision-free trajectory toward the chosen candidate
  Kept,     // nothing new was safe; the previous trajectory is still collision free
  Stopped,  // nothing safe at all: a stop trajectory (status NoPath) brings the vehicle to rest
  Reached,  // within goal_tolerance of the goal: nothing to do
};
const char* to_string(ReplanOutcome o);

struct ReplanResult {
  ReplanOutcome outcome = ReplanOutcome::Stopped;
  /// The trajectory to send (Planned, Stopped); null when the vehicle should go on as it is.
  std::shared_ptr<const Trajectory> trajectory;
  std::optional<Candidate> chosen;  // the accepted candidate (Planned)
  int n_candidates = 0;             // valid candidates scored
  int attempts = 0;                 // loco plans tried
  bool stuck = false;               // the stuck detector was on for this re-plan
  /// Heading to command (rad, world frame); see ExplorerOptions::heading_lookahead. Unset when
  /// Reached (keep the heading).
  std::optional<double> heading;
  /// The vehicle was closer to an obstacle than the radius (map error, a surface seen late):
  /// this re-plan checked against the smaller distance it had, so that it can move away.
  bool escape = false;
  /// The plan sent passed the hard check only in the map's own distances: it comes closer than
  /// the radius to where an uncertain surface may be (always false with uncertainty_scales 0).
  bool uncertain = false;
};

class LocalExplorer {
 public:
  /// Throws std::invalid_argument for bad options (see validate()).
  LocalExplorer(ExplorerOptions options, std::uint64_t seed);

  /// One re-plan at absolute time `time` from the vehicle state at that time. Trajectories
  /// returned start at `time` and carry `goal_id`.
  ReplanResult replan(const MapQuery& map, double time, const VehicleState& state,
                      const Eigen::Vector3d& goal, int goal_id);

  /// The trajectory the vehicle is flying (the last one returned), or null.
  const std::shared_ptr<const Trajectory>& current() const { return current_; }
  const ExplorerOptions& options() const { return options_; }

 private:
  double heading_for(const ReplanResult& r, const VehicleState& state, double time, const CostToGo* ctg) const;

  ExplorerOptions options_;
  Rng rng_;
  std::shared_ptr<const Trajectory> current_;
  struct Stamped {
    double time;
    Eigen::Vector3d position;
  };
  int history_goal_ = -1;
  std::deque<Stamped> history_;  // positions of the last stuck_time seconds (every re-plan)
  std::deque<Stamped> trail_;    // positions every trail_spacing metres, last trail_time seconds
  std::vector<Eigen::Vector3d> trail_points_;
};

/// True when the part of `trajectory` from `from_time` (s since its t_start) to its end keeps a
/// map distance above `radius` at every `dt`; unknown space (no distance) is a collision.
bool remaining_collision_free(const MapQuery& map, const Trajectory& trajectory, double from_time,
                              double radius, double dt);

/// A trajectory that brings the vehicle from `state` to rest along its current direction of
/// travel with deceleration about `a_max` (one quintic segment matching position, velocity and
/// acceleration; duration 1.5 |v| / a_max, at least 0.25 s, so that the peak deceleration is
/// a_max when the vehicle is not accelerating). Status NoPath, `detail` says why.
Trajectory stop_trajectory(const VehicleState& state, double a_max, double t_start);

/// The stop of stop_trajectory (same duration T, same deceleration along the direction of
/// travel) when it keeps a map distance above `radius` after its start, sampled every `dt`;
/// else the one of 24 swerving stops - rest point moved by 1/3, 2/3 or all of
/// a_max T^2 / 5.774 (so that the sideways peak acceleration is at most a_max: a rest-to-rest
/// quintic over T peaks at 5.774 offset / T^2) in one of 8 horizontal directions 45 deg apart -
/// whose smallest map distance after the start is the largest, if it is larger than the
/// straight stop's (unknown space counts as distance 0). Deterministic: ties go to the
/// straight stop, then to the smaller offset, then to the first direction counter-clockwise
/// from +x. Status NoPath.
Trajectory evasive_stop_trajectory(const MapQuery& map, const VehicleState& state, double a_max, double t_start,
                                   double radius, double dt);

}  // namespace augplan::explore
