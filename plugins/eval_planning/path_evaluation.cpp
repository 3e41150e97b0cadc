#include "path_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace augplan::eval_planning {

TimedPoints sample_trajectory(const Trajectory& traj, double dt) {
  if (!(dt > 0)) throw std::invalid_argument("sample_trajectory: dt must be positive");
  TimedPoints out;
  if (traj.empty()) return out;
  const double T = traj.duration();
  // Integer steps (not t += dt) so that the sample times do not drift.
  const auto n = static_cast<std::int64_t>(std::floor(T / dt + 1e-9));
  for (std::int64_t k = 0; k <= n; ++k) {
    out.t.push_back(static_cast<double>(k) * dt);
    out.p.push_back(traj.evaluate(out.t.back()));
  }
  if (T - out.t.back() > 1e-9) {
    out.t.push_back(T);
    out.p.push_back(traj.evaluate(T));
  }
  return out;
}

TimedPoints from_path(const std::vector<Eigen::Vector3d>& waypoints) {
  TimedPoints out;
  double s = 0;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    if (i > 0) s += (waypoints[i] - waypoints[i - 1]).norm();
    out.t.push_back(s);
    out.p.push_back(waypoints[i]);
  }
  return out;
}

double polyline_length(const std::vector<Eigen::Vector3d>& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

std::optional<double> known_map_distance(const MapQuery& map, const Eigen::Vector3d& p) {
  if (map.state(p) == VoxelState::Unknown) return std::nullopt;
  const auto d = map.distance(p);
  return d ? std::optional<double>(d->distance) : std::nullopt;
}

namespace {

/// Collision state of one point against the map, with the planner's rules.
bool map_collides(const MapQuery& map, const Eigen::Vector3d& p, double radius, double& min_clear) {
  const VoxelState s = map.state(p);
  const auto d = map.distance(p);
  if (d && s != VoxelState::Unknown) min_clear = std::min(min_clear, d->distance);
  if (s != VoxelState::Free || !d) return true;
  return !(d->distance > radius);
}

/// The material of the surface nearest to p (at distance d > 0): the nearest hit of rays down
/// the signed distance's gradient (central differences) and toward the 26 neighbours of a voxel
/// (where the gradient vanishes, e.g. midway between two door jambs).
Material nearest_material(const WorldModel& world, const Eigen::Vector3d& p, double d) {
  if (!(d > 0)) return Material::None;
  constexpr double h = 1e-3;  // m
  Eigen::Vector3d g;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e[i] = h;
    g[i] = (world.signed_distance(p + e) - world.signed_distance(p - e)) / (2 * h);
  }
  std::vector<Eigen::Vector3d> directions;
  if (g.norm() > 1e-6) directions.push_back(-g.normalized());
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x || y || z) directions.push_back(Eigen::Vector3d(x, y, z).normalized());
  std::optional<RayHit> nearest;
  for (const auto& dir : directions) {
    const auto hit = world.raycast(p, dir, 2 * d + 0.05);
    if (hit && (!nearest || hit->distance < nearest->distance - 1e-9)) nearest = hit;
  }
  return nearest ? nearest->material : Material::None;
}

}  // namespace

PlanningEvalResult evaluate_curve(const TimedPoints& curve, const Eigen::Vector3d& start,
                                  const Eigen::Vector3d& goal, const MapQuery* map, const WorldModel* world,
                                  const PlanningEvalParams& o) {
  if (curve.p.empty() || curve.p.size() != curve.t.size())
    throw std::invalid_argument("evaluate_curve: empty curve or mismatched times");
  PlanningEvalResult r;
  r.final_distance = (curve.p.back() - goal).norm();
  r.reached = r.final_distance <= o.goal_tolerance;
  r.path_length = polyline_length(curve.p);
  r.straight_line = (goal - start).norm();
  r.relative_length = r.straight_line > 0 ? r.path_length / r.straight_line : 0.0;
  r.duration = curve.t.back() - curve.t.front();

  const double step = o.check_step > 0 ? o.check_step : map ? 0.5 * map->resolution() : 0.05;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  bool hit_map = false, hit_world = false;
  double clear_map = kInf, clear_world = kInf;
  PlanningEvalResult::Closest closest;
  auto check = [&](const Eigen::Vector3d& p, double t) {
    if (map && map_collides(*map, p, o.collision_radius, clear_map)) hit_map = true;
    if (world) {
      const double d = world->signed_distance(p);
      if (d < clear_world) closest.point = p, closest.t = t;
      clear_world = std::min(clear_world, d);
      if (!(d > o.collision_radius)) hit_world = true;
    }
  };
  if (map || world) {
    check(curve.p.front(), curve.t.front());
    for (std::size_t i = 1; i < curve.p.size(); ++i) {
      const Eigen::Vector3d a = curve.p[i - 1], b = curve.p[i];
      const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
      for (int k = 1; k <= n; ++k) {
        const double f = static_cast<double>(k) / n;
        check(a + (b - a) * f, curve.t[i - 1] + (curve.t[i] - curve.t[i - 1]) * f);
      }
    }
  }
  if (world && std::isfinite(clear_world)) {
    closest.material = nearest_material(*world, closest.point, clear_world);
    if (map) closest.map_distance = known_map_distance(*map, closest.point);
    r.closest_world = closest;
  }
  if (map) {
    r.collision_map = hit_map;
    r.min_clearance_map = clear_map;
  }
  if (world) {
    r.collision_world = hit_world;
    r.min_clearance_world = clear_world;
  }
  return r;
}

}  // namespace augplan::eval_planning
