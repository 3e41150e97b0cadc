#include "augplan/rrt/map_validity.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace augplan::rrt {

const char* to_string(PointCheck c) {
  switch (c) {
    case PointCheck::Valid: return "valid";
    case PointCheck::OutsideBounds: return "outside the planning bounds";
    case PointCheck::Unknown: return "in unknown space";
    case PointCheck::Occupied: return "in occupied space";
    case PointCheck::TooClose: return "closer to an obstacle than the collision radius";
  }
  return "?";
}

MapValidity::MapValidity(const MapQuery& map, double collision_radius,
                         std::optional<Eigen::AlignedBox3d> bounds, double step)
    : map_(map), radius_(collision_radius), bounds_(map.bounds()),
      step_(step > 0 ? step : 0.5 * map.resolution()) {
  if (bounds) bounds_ = bounds_.intersection(*bounds);
  if (!(step_ > 0) || !std::isfinite(step_))
    throw std::invalid_argument("MapValidity: map resolution must be positive and finite");
}

PointCheck MapValidity::check(const Eigen::Vector3d& p) const {
  if (bounds_.isEmpty() || !bounds_.contains(p)) return PointCheck::OutsideBounds;
  const VoxelState s = map_.state(p);
  if (s == VoxelState::Unknown) return PointCheck::Unknown;
  if (s == VoxelState::Occupied) return PointCheck::Occupied;
  const auto d = map_.distance(p);
  if (!d) return PointCheck::Unknown;  // no distance: not observed well enough to plan through
  if (!(d->distance > radius_)) return PointCheck::TooClose;
  return PointCheck::Valid;
}

bool MapValidity::segment_valid(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  return valid(a) && !first_invalid(a, b);
}

std::optional<double> MapValidity::first_invalid(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  const double length = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length / step_)));
  for (int i = 1; i <= n; ++i) {
    const double f = static_cast<double>(i) / n;
    if (!valid(a + f * (b - a))) return static_cast<double>(i - 1) / n;
  }
  return std::nullopt;
}

std::string MapValidity::explain(const Eigen::Vector3d& p) const {
  const PointCheck c = check(p);
  char buf[160];
  if (c == PointCheck::TooClose) {
    std::snprintf(buf, sizeof buf, "ESDF distance %.3f m <= collision radius %.3f m", map_.distance(p)->distance,
                  radius_);
    return buf;
  }
  return to_string(c);
}

}  // namespace augplan::rrt
