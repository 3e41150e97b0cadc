// check_trajectory(): sampled clearance of a trajectory against a map.
#include <algorithm>
#include <cmath>
#include <limits>

#include "augplan/trajectory/local_planning.hpp"
#include "augplan/trajectory/polynomial.hpp"

namespace augplan::trajectory {

TrajectoryCheck check_trajectory(const MapQuery& map, const std::vector<PolynomialSegment>& segments, double radius,
                                 bool unknown_is_occupied, double dt) {
  TrajectoryCheck r;
  r.min_distance = std::numeric_limits<double>::infinity();
  if (segments.empty()) return r;
  dt = std::max(dt, 1e-4);
  const double duration = total_duration(segments);
  const auto steps = static_cast<long>(std::ceil(duration / dt - 1e-9));
  for (long k = 0; k <= steps; ++k) {
    const double t = std::min(k * dt, duration);  // the last sample is the end point
    const auto sample = map.distance(evaluate(segments, t));
    bool violation = false;
    if (!sample) {
      r.hit_unknown = true;
      if (unknown_is_occupied) {
        violation = true;
        r.min_distance = -std::numeric_limits<double>::infinity();
      }
    } else {
      r.min_distance = std::min(r.min_distance, sample->distance);
      violation = sample->distance < radius;
    }
    if (violation && r.collision_free) {
      r.collision_free = false;
      r.first_violation = t;
    }
  }
  return r;
}

}  // namespace augplan::trajectory
