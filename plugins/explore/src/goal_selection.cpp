// Intermediate goal selection; see goal_selection.hpp.
#include "augplan/explore/goal_selection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace augplan::explore {

// MapQuery::observed_state, so that map.tsdf's hallucinated obstacles near the robot count as
// unobserved (there is something to see there).
Observation observe(const MapQuery& map, const Eigen::Vector3d& p_world) {
  switch (map.observed_state(p_world)) {
    case VoxelState::Free: return Observation::Free;
    case VoxelState::Occupied: return Observation::Obstacle;
    case VoxelState::Unknown: break;
  }
  return Observation::Unobserved;
}

namespace {

constexpr double kPi = 3.14159265358979323846;

double gain_with(const MapQuery& map, const Eigen::Vector3d& position,
                 double yaw, const GoalSelectionOptions& o) {
  const double step = o.ray_step > 0 ? o.ray_step : 2.0 * map.resolution();
  const int n_steps = std::max(1, static_cast<int>(std::floor(o.sensor_range / step)));
  int unobserved = 0, total = 0;
  for (int iv = 0; iv < o.rays_v; ++iv) {
    const double fv = o.rays_v > 1 ? static_cast<double>(iv) / (o.rays_v - 1) - 0.5 : 0.0;
    const double pitch = o.camera_pitch + fv * o.vfov;  // positive = down
    for (int ih = 0; ih < o.rays_h; ++ih) {
      const double fh = o.rays_h > 1 ? static_cast<double>(ih) / (o.rays_h - 1) - 0.5 : 0.0;
      const double a = yaw + fh * o.hfov;
      const Eigen::Vector3d dir(std::cos(pitch) * std::cos(a), std::cos(pitch) * std::sin(a), -std::sin(pitch));
      // Every sample the ray could reach counts in the total, so a ray stopped early by an
      // obstacle lowers the gain (nothing behind it will be seen).
      total += n_steps;
      for (int k = 1; k <= n_steps; ++k) {
        const Observation s = observe(map, position + (k * step) * dir);
        if (s == Observation::Obstacle) break;
        if (s == Observation::Unobserved) ++unobserved;
      }
    }
  }
  return total > 0 ? static_cast<double>(unobserved) / total : 0.0;
}

/// Clearance at p when p is a valid intermediate goal: observed free (not merely cleared around
/// the robot by map.tsdf's clear sphere) with distance above the radius.
std::optional<double> clearance_at(const MapQuery& map, const Eigen::Vector3d& p,
                                   double radius) {
  if (map.state(p) != VoxelState::Free || observe(map, p) != Observation::Free) return std::nullopt;
  const auto d = map.distance(p);
  if (!d || !(d->distance > radius)) return std::nullopt;
  return d->distance;
}

}  // namespace

const char* to_string(CandidateKind k) {
  switch (k) {
    case CandidateKind::Goal: return "goal";
    case CandidateKind::Direct: return "direct";
    case CandidateKind::Path: return "path";
    case CandidateKind::Direction: return "direction";
    case CandidateKind::Random: return "random";
  }
  return "?";
}

double information_gain(const MapQuery& map, const Eigen::Vector3d& position, double yaw,
                        const GoalSelectionOptions& options) {
  return gain_with(map, position, yaw, options);
}

bool segment_free(const MapQuery& map, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * map.resolution()))));
  for (int k = 0; k <= n; ++k) {
    const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(k) / n);
    const auto d = map.distance(p);
    if (!d || !(d->distance > radius)) return false;
  }
  return true;
}

Selection select_goals(const MapQuery& map, const Eigen::Vector3d& position, const Eigen::Vector3d& goal,
                       const GoalSelectionOptions& o, Rng& rng, const Guidance& guidance) {
  const Eigen::Vector3d to_goal = goal - position;
  const double goal_distance = to_goal.norm();

  // Generate first (all random numbers drawn in a fixed order), then evaluate.
  std::vector<std::pair<Eigen::Vector3d, CandidateKind>> points;
  if (goal_distance <= o.horizon) points.emplace_back(goal, CandidateKind::Goal);
  else if (goal_distance > 1e-9) points.emplace_back(position + to_goal * (o.horizon / goal_distance), CandidateKind::Direct);
  // Points down the optimistic path: where the goal may be reachable around what is known.
  const CostToGo* ctg = guidance.cost_to_go;
  // Also when the goal is within the horizon: behind a wall it is not reachable in a straight
  // line, and the optimistic path (through the door) is the way there.
  if (ctg) {
    // The farthest point down the path within the horizon that is itself a valid candidate:
    // the path usually runs into unobserved space within the horizon (it is optimistic), and the
    // fixed fractions below then all fall outside known free space, leaving only random points.
    const double step = 2.0 * map.resolution();
    for (double l = o.horizon; l >= o.min_step; l -= step) {
      const auto q = ctg->along_path(position, l);
      if (!q) break;
      if (clearance_at(map, *q, o.collision_radius) && segment_free(map, position, *q, o.collision_radius)) {
        points.emplace_back(*q, CandidateKind::Path);
        break;
      }
    }
    for (const double f : {1.0, 0.5, 0.25})
      if (const auto q = ctg->along_path(position, f * o.horizon)) points.emplace_back(*q, CandidateKind::Path);
  }
  const double yaw0 = goal_distance > 1e-9 ? std::atan2(to_goal.y(), to_goal.x()) : 0.0;
  for (int i = 0; i < o.n_directions; ++i) {
    const double a = yaw0 + 2.0 * kPi * i / o.n_directions;
    points.emplace_back(position + o.horizon * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0), CandidateKind::Direction);
  }
  for (int i = 0; i < o.n_random; ++i) {
    // Uniform in the horizontal annulus area, uniform climb.
    const double r = std::sqrt(rng.uniform(o.min_step * o.min_step, o.horizon * o.horizon));
    const double a = rng.uniform(-kPi, kPi);
    const double dz = rng.uniform(-o.max_climb, o.max_climb);
    points.emplace_back(position + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), dz), CandidateKind::Random);
  }

  std::optional<double> h_here;
  if (ctg) h_here = ctg->at(position);
  const double w_gain = o.w_gain * guidance.gain_scale;
  const double two_s2 = 2.0 * o.visited_radius * o.visited_radius;

  Selection sel;
  sel.n_sampled = static_cast<int>(points.size());
  std::vector<Candidate> valid;
  for (const auto& [p, kind] : points) {
    const auto clearance = clearance_at(map, p, o.collision_radius);
    if (!clearance || !segment_free(map, position, p, o.collision_radius)) continue;
    Candidate c;
    c.position = p;
    c.kind = kind;
    const Eigen::Vector3d step = p - position;
    c.yaw = step.head<2>().norm() > 1e-9 ? std::atan2(step.y(), step.x()) : yaw0;
    if (h_here) {
      const auto h = ctg->at(p);
      c.progress = h ? *h_here - *h : -o.horizon;
    } else {
      c.progress = goal_distance - (goal - p).norm();
    }
    if (guidance.trail && o.w_visited != 0.0 && two_s2 > 0) {
      double d2 = std::numeric_limits<double>::infinity();
      for (const auto& q : *guidance.trail) d2 = std::min(d2, (q - p).squaredNorm());
      if (std::isfinite(d2)) c.visited = std::exp(-d2 / two_s2);
    }
    c.gain = w_gain != 0.0 ? gain_with(map, p, c.yaw, o) : 0.0;
    c.clearance = *clearance;
    const double deficit = o.clearance_target > 0 ? std::max(0.0, 1.0 - c.clearance / o.clearance_target) : 0.0;
    c.score = o.w_progress * c.progress + w_gain * c.gain - o.w_clearance * deficit - o.w_visited * c.visited;
    valid.push_back(c);
  }
  // The goal itself, when reachable in a straight line, is always tried first.
  std::stable_sort(valid.begin(), valid.end(), [](const Candidate& a, const Candidate& b) {
    const bool ga = a.kind == CandidateKind::Goal, gb = b.kind == CandidateKind::Goal;
    if (ga != gb) return ga;
    return a.score > b.score;
  });
  sel.ranked = std::move(valid);
  return sel;
}

}  // namespace augplan::explore
