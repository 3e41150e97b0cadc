// Segment-time heuristics from v_max / a_max.
#include "augplan/trajectory/segment_times.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace augplan::trajectory {

TimeHeuristic time_heuristic_from(const std::string& name) {
  if (name == "ramp") return TimeHeuristic::Ramp;
  if (name == "nfabian") return TimeHeuristic::Nfabian;
  throw std::invalid_argument("unknown time heuristic '" + name + "' (expected ramp or nfabian)");
}

double ramp_time(double distance, double v_max, double a_max) {
  const double accel_time = v_max / a_max;                 // to reach v_max from rest
  const double accel_distance = 0.5 * v_max * accel_time;  // covered meanwhile
  if (distance < 2.0 * accel_distance) return 2.0 * std::sqrt(distance / a_max);  // triangle profile
  return 2.0 * accel_time + (distance - 2.0 * accel_distance) / v_max;             // trapezoid
}

double nfabian_time(double distance, double v_max, double a_max, double magic) {
  return 2.0 * distance / v_max * (1.0 + magic * v_max / a_max * std::exp(-2.0 * distance / v_max));
}

std::vector<double> estimate_segment_times(const std::vector<Eigen::Vector3d>& waypoints, double v_max,
                                           double a_max, TimeHeuristic heuristic, double min_time) {
  if (!(v_max > 0.0) || !(a_max > 0.0)) throw std::invalid_argument("v_max and a_max must be positive");
  std::vector<double> times;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const double d = (waypoints[i] - waypoints[i - 1]).norm();
    const double t = heuristic == TimeHeuristic::Ramp ? ramp_time(d, v_max, a_max) : nfabian_time(d, v_max, a_max);
    times.push_back(std::max(t, min_time));
  }
  return times;
}

}  // namespace augplan::trajectory
