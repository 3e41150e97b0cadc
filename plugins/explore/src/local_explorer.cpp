// The re-planning loop of plan.local_explorer; see local_explorer.hpp.
#include "augplan/explore/local_explorer.hpp"

#include "augplan/explore/cautious_map.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace augplan::explore {
namespace {

void require(bool ok, const char* field, const std::string& why) {
  if (!ok) throw std::invalid_argument(std::string(field) + ": " + why);
}

constexpr double kPi = 3.14159265358979323846;

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }

}  // namespace

const char* to_string(ReplanOutcome o) {
  switch (o) {
    case ReplanOutcome::Planned: return "planned";
    case ReplanOutcome::Kept: return "kept";
    case ReplanOutcome::Stopped: return "stopped";
    case ReplanOutcome::Reached: return "reached";
  }
  return "?";
}

void validate(const ExplorerOptions& o) {
  const GoalSelectionOptions& s = o.selection;
  require(s.min_step > 0, "min_step", "must be > 0 m");
  require(s.horizon > s.min_step, "horizon", "must exceed min_step (" + std::to_string(s.min_step) + " m)");
  require(s.n_random >= 0, "n_candidates", "must be >= 0");
  require(s.n_directions >= 0, "n_directions", "must be >= 0");
  require(s.max_climb >= 0, "max_climb", "must be >= 0 m");
  require(s.sensor_range > 0, "sensor_range", "must be > 0 m");
  require(s.hfov > 0 && s.hfov < 2 * 3.14159265358979323846, "hfov_deg", "must be in (0, 360) deg");
  require(s.vfov > 0 && s.vfov < 3.14159265358979323846, "vfov_deg", "must be in (0, 180) deg");
  require(s.rays_h >= 1, "gain_rays_h", "must be >= 1");
  require(s.rays_v >= 1, "gain_rays_v", "must be >= 1");
  require(s.ray_step >= 0, "ray_step", "must be >= 0 m");
  require(s.clearance_target >= 0, "clearance_target", "must be >= 0 m");
  require(o.loco.collision_radius > 0, "collision_radius", "must be > 0 m");
  require(o.loco.v_max > 0, "v_max", "must be > 0 m/s");
  require(o.loco.a_max > 0, "a_max", "must be > 0 m/s^2");
  require(o.max_attempts >= 1, "max_attempts", "must be >= 1");
  require(o.goal_tolerance >= 0, "goal_tolerance", "must be >= 0 m");
  require(o.check_dt > 0, "check_dt", "must be > 0 s");
  require(o.safety_margin >= 0, "safety_margin", "must be >= 0 m");
  require(o.uncertainty_scales >= 0, "uncertainty_scales", "must be >= 0");
  require(o.uncertain_v_max >= 0, "uncertain_v_max", "must be >= 0 m/s");
  require(o.guidance.resolution > 0, "guidance_resolution", "must be > 0 m");
  require(o.guidance.margin >= 0, "guidance_margin", "must be >= 0 m");
  require(o.guidance.max_extent > 0, "guidance_max_extent", "must be > 0 m");
  require(o.guidance.clearance >= 0, "guidance_clearance", "must be >= 0 m");
  require(o.guidance.clearance_weight >= 0, "guidance_clearance_weight", "must be >= 0");
  require(o.stuck_time >= 0, "stuck_time", "must be >= 0 s");
  require(o.stuck_distance >= 0, "stuck_distance", "must be >= 0 m");
  require(o.stuck_gain_scale >= 0, "stuck_gain_scale", "must be >= 0");
  require(s.w_visited >= 0, "w_visited", "must be >= 0");
  require(s.visited_radius > 0, "visited_radius", "must be > 0 m");
  require(o.trail_spacing > 0, "trail_spacing", "must be > 0 m");
  require(o.trail_time >= 0, "trail_time", "must be >= 0 s");
  require(o.heading_lookahead >= 0, "heading_lookahead", "must be >= 0 s");
  require(o.heading_min_speed >= 0, "heading_min_speed", "must be >= 0 m/s");
  require(o.scan_step >= 0 && o.scan_step <= kPi, "scan_step_deg", "must be in [0, 180] deg");
}

LocalExplorer::LocalExplorer(ExplorerOptions options, std::uint64_t seed) : options_(std::move(options)), rng_(seed) {
  options_.selection.collision_radius = options_.loco.collision_radius + options_.safety_margin;
  options_.guidance.radius = options_.loco.collision_radius;
  validate(options_);
}

ReplanResult LocalExplorer::replan(const MapQuery& map, double time, const VehicleState& state,
                                   const Eigen::Vector3d& goal, int goal_id) {
  ReplanResult out;
  if ((goal - state.position).norm() <= options_.goal_tolerance) {
    out.outcome = ReplanOutcome::Reached;
    return out;
  }
  double radius = options_.loco.collision_radius + options_.safety_margin;
  // Closer to an obstacle than the radius (the map moved a surface closer after the plan was
  // checked): every check from here would fail at the start point and the vehicle would never
  // move again. Check against the distance it has (less a little), so it can back away.
  if (const auto d = map.distance(state.position); d && d->distance <= radius) {
    radius = std::max(0.5 * options_.loco.collision_radius, d->distance - 0.02);
    out.escape = true;
  }
  GoalSelectionOptions selection = options_.selection;
  selection.collision_radius = radius;
  trajectory::LocoOptions loco = options_.loco;  // loco's own final check uses its radius
  if (out.escape) loco.collision_radius = std::min(loco.collision_radius, radius);

  // Memory of this goal's flight: the stuck detector's window and the trail.
  if (goal_id != history_goal_) history_.clear(), trail_.clear(), history_goal_ = goal_id;
  history_.push_back({time, state.position});
  while (history_.size() > 1 && history_[1].time <= time - options_.stuck_time) history_.pop_front();
  if (trail_.empty() || (trail_.back().position - state.position).norm() >= options_.trail_spacing)
    trail_.push_back({time, state.position});
  while (!trail_.empty() && trail_.front().time < time - options_.trail_time) trail_.pop_front();
  if (options_.stuck_time > 0 && history_.front().time <= time - options_.stuck_time) {
    out.stuck = true;
    for (const Stamped& h : history_)
      if ((h.position - state.position).norm() > options_.stuck_distance) out.stuck = false;
  }

  Guidance guidance;
  std::optional<CostToGo> ctg;
  if (options_.use_guidance) {
    ctg = CostToGo::compute(map, state.position, goal, options_.guidance);
    guidance.cost_to_go = &*ctg;
  }
  if (out.stuck) {
    trail_points_.clear();
    for (const Stamped& t : trail_) trail_points_.push_back(t.position);
    guidance.trail = &trail_points_;
    guidance.gain_scale = options_.stuck_gain_scale;
  }
  const Selection sel = select_goals(map, state.position, goal, selection, rng_, guidance);
  const CostToGo* guide = ctg ? &*ctg : nullptr;
  out.n_candidates = static_cast<int>(sel.ranked.size());

  // Caution shapes the plan, not the choice: loco optimises each candidate's plan in the
  // cautious view (pushed away from uncertain surfaces where it has room); the plan is sent when
  // it passes there, or else when it passes in the map's own distances (flagged uncertain), so
  // the candidates are tried in the same order as without caution and no passage is closed.
  const bool cautious = options_.uncertainty_scales > 0;
  const CautiousMap cautious_view(map, options_.uncertainty_scales);
  const MapQuery& plan_map = cautious ? static_cast<const MapQuery&>(cautious_view) : map;
  // A plan that loco finished (in collision only in the view, perhaps) and that the hard check
  // (unknown = occupied) passes in the map's own distances.
  auto passes_in_map = [&](const trajectory::LocalPlanResult& p) {
    return (p.status == PlanStatus::Success || p.status == PlanStatus::InCollision) && !p.segments.empty() &&
           trajectory::check_trajectory(map, p.segments, radius, true, options_.check_dt).collision_free;
  };
  for (const Candidate& c : sel.ranked) {
    if (out.attempts >= options_.max_attempts) break;
    ++out.attempts;
    trajectory::LocalPlanRequest req;
    req.start_position = state.position;
    req.start_velocity = state.velocity;
    req.start_acceleration = state.acceleration;
    req.goal_position = c.position;
    req.num_segments = 3;
    trajectory::LocalPlanResult plan = trajectory::plan_local_trajectory(plan_map, req, loco);
    if (plan.segments.empty()) continue;
    // Loco only softens collisions; the hard check (unknown = occupied) decides.
    const bool safe = plan.status == PlanStatus::Success &&
                      trajectory::check_trajectory(plan_map, plan.segments, radius, true, options_.check_dt).collision_free;
    const bool safe_in_map = !safe && cautious && passes_in_map(plan);
    if (!safe && !safe_in_map) continue;
    if (safe_in_map && options_.uncertain_v_max > 0 && options_.uncertain_v_max < loco.v_max) {
      trajectory::LocoOptions slow = loco;
      slow.v_max = options_.uncertain_v_max;
      trajectory::LocalPlanResult slower = trajectory::plan_local_trajectory(plan_map, req, slow);
      if (passes_in_map(slower)) plan = std::move(slower);
    }
    auto traj = std::make_shared<Trajectory>();
    traj->stamp = time;
    traj->t_start = time;
    traj->segments = std::move(plan.segments);
    traj->status = PlanStatus::Success;
    traj->goal_id = goal_id;
    traj->detail = std::string("toward ") + to_string(c.kind) + " candidate";
    current_ = traj;
    out.outcome = ReplanOutcome::Planned;
    out.trajectory = std::move(traj);
    out.chosen = c;
    out.uncertain = safe_in_map;
    out.heading = heading_for(out, state, time, guide);
    return out;
  }

  // Fallback 1: the trajectory being flown, if what is left of it is still safe in this map.
  if (current_ && current_->status == PlanStatus::Success &&
      remaining_collision_free(map, *current_, time - current_->t_start, radius, options_.check_dt)) {
    out.outcome = ReplanOutcome::Kept;
    out.heading = heading_for(out, state, time, guide);
    return out;
  }
  // Fallback 2: brake to rest. A stop already being flown is not sent again - unless, with
  // evasive_stop, what is left of it is unsafe in this map: then it is made again from here.
  out.outcome = ReplanOutcome::Stopped;
  out.heading = heading_for(out, state, time, guide);
  if (current_ && current_->status == PlanStatus::NoPath &&
      (!options_.evasive_stop ||
       remaining_collision_free(map, *current_, time - current_->t_start, radius, options_.check_dt)))
    return out;
  auto stop = std::make_shared<Trajectory>(
      options_.evasive_stop ? evasive_stop_trajectory(map, state, options_.loco.a_max, time, radius, options_.check_dt)
                            : stop_trajectory(state, options_.loco.a_max, time));
  stop->goal_id = goal_id;
  current_ = stop;
  out.trajectory = std::move(stop);
  return out;
}

double LocalExplorer::heading_for(const ReplanResult& r, const VehicleState& state, double time,
                                  const CostToGo* ctg) const {
  // Moving: look where the plan goes a little ahead (the camera must see the space the next
  // re-plans fly into; yaw lags behind a turn otherwise).
  if (current_ && !current_->empty() && r.outcome != ReplanOutcome::Stopped) {
    const double tau = std::min(time - current_->t_start + options_.heading_lookahead, current_->duration());
    const Eigen::Vector3d v = current_->evaluate(tau, 1);
    if (v.head<2>().norm() >= options_.heading_min_speed) return std::atan2(v.y(), v.x());
  }
  if (r.chosen) {
    const Eigen::Vector3d d = r.chosen->position - state.position;
    if (d.head<2>().norm() > 1e-6) return std::atan2(d.y(), d.x());
  }
  // Nothing to go to in view: face the guide's way out, then look around.
  if (r.n_candidates == 0) {
    if (ctg) {
      if (const auto q = ctg->along_path(state.position, 1.5)) {
        const Eigen::Vector3d d = *q - state.position;
        if (d.head<2>().norm() > 0.3) {
          const double toward = std::atan2(d.y(), d.x());
          if (std::abs(wrap(toward - state.yaw)) > 0.5 * options_.scan_step) return toward;
        }
      }
    }
    return wrap(state.yaw + options_.scan_step);
  }
  return state.yaw;
}

bool remaining_collision_free(const MapQuery& map, const Trajectory& trajectory, double from_time,
                              double radius, double dt) {
  if (trajectory.empty()) return false;
  const double T = trajectory.duration();
  for (double t = std::max(0.0, from_time);; t += dt) {
    const double tc = std::min(t, T);
    const auto d = map.distance(trajectory.evaluate(tc, 0));
    if (!d || !(d->distance > radius)) return false;
    if (tc >= T) return true;
  }
}

namespace {

// The quintic from (p, v, a) at 0 to rest at `rest` at T.
PolynomialSegment quintic_to_rest(const VehicleState& s, const Eigen::Vector3d& rest, double T) {
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  A(0, 0) = 1;
  A(1, 1) = 1;
  A(2, 2) = 2;
  for (int k = 0; k < 6; ++k) {
    A(3, k) = std::pow(T, k);
    if (k >= 1) A(4, k) = k * std::pow(T, k - 1);
    if (k >= 2) A(5, k) = k * (k - 1) * std::pow(T, k - 2);
  }
  Eigen::Matrix<double, 6, 3> b = Eigen::Matrix<double, 6, 3>::Zero();
  b.row(0) = s.position.transpose();
  b.row(1) = s.velocity.transpose();
  b.row(2) = s.acceleration.transpose();
  b.row(3) = rest.transpose();
  PolynomialSegment seg;
  seg.duration = T;
  seg.coefficients = A.partialPivLu().solve(b).transpose();
  return seg;
}

// The smallest map distance along the trajectory after its start (every dt, and at its end);
// unknown space counts as 0.
double smallest_distance_after_start(const MapQuery& map, const Trajectory& traj, double dt) {
  double smallest = std::numeric_limits<double>::infinity();
  const double T = traj.duration();
  for (double t = dt;; t += dt) {
    const double tc = std::min(t, T);
    const auto d = map.distance(traj.evaluate(tc, 0));
    smallest = std::min(smallest, d ? d->distance : 0.0);
    if (tc >= T) return smallest;
  }
}

}  // namespace

Trajectory evasive_stop_trajectory(const MapQuery& map, const VehicleState& s, double a_max, double t_start,
                                   double radius, double dt) {
  Trajectory traj = stop_trajectory(s, a_max, t_start);
  double best = smallest_distance_after_start(map, traj, dt);
  if (best > radius) return traj;
  const double T = traj.duration();  // the straight stop's: the swerves brake as long
  const Eigen::Vector3d straight_rest = s.position + 0.5 * T * s.velocity;
  const double max_offset = a_max * T * T / 5.774;
  Trajectory swerve = traj;
  swerve.detail = "no safe trajectory: stopping, swerving";
  std::optional<PolynomialSegment> chosen;
  for (int step = 1; step <= 3; ++step)
    for (int k = 0; k < 8; ++k) {
      const double angle = k * kPi / 4;
      const Eigen::Vector3d offset = step * max_offset / 3 * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
      swerve.segments = {quintic_to_rest(s, straight_rest + offset, T)};
      const double d = smallest_distance_after_start(map, swerve, dt);
      if (d > best) best = d, chosen = swerve.segments.front();
    }
  if (!chosen) return traj;
  swerve.segments = {*chosen};
  return swerve;
}

Trajectory stop_trajectory(const VehicleState& s, double a_max, double t_start) {
  const double T = std::max(0.25, 1.5 * s.velocity.norm() / a_max);
  // Quintic with p, v, a at both ends and rest at p0 + v0 T / 2. For a0 = 0 this is
  // v(t) = v0 (1 - 3 u^2 + 2 u^3), u = t / T, whose peak deceleration is 1.5 |v0| / T = a_max.
  Trajectory traj;
  traj.stamp = t_start;
  traj.t_start = t_start;
  traj.segments = {quintic_to_rest(s, s.position + 0.5 * T * s.velocity, T)};
  traj.status = PlanStatus::NoPath;
  traj.detail = "no safe trajectory: stopping";
  return traj;
}

}  // namespace augplan::explore
