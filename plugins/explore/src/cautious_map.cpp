// The planner's cautious view of a map; see cautious_map.hpp.
#include "augplan/explore/cautious_map.hpp"

namespace augplan::explore {

std::optional<DistanceSample> CautiousMap::distance(const Eigen::Vector3d& p) const {
  auto d = map_.distance(p);
  if (!d || scales_ <= 0 || !(d->distance > 0)) return d;
  // The gradient of a distance field is unit length away from the nearest surface; a zero one
  // (some corners without distance) gives no direction to the surface.
  if (d->gradient.squaredNorm() < 0.25) return d;
  const Eigen::Vector3d nearest = p - d->distance * d->gradient.normalized();
  if (const auto b = map_.surface_scale(nearest)) d->distance -= scales_ * *b;
  return d;
}

}  // namespace augplan::explore
