// augplan trajectory library — segment-time estimates from speed and acceleration limits.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace augplan::trajectory {

enum class TimeHeuristic { Ramp, Nfabian };

/// "ramp" or "nfabian"; throws std::invalid_argument otherwise.
TimeHeuristic time_heuristic_from(const std::string& name);

/// Velocity-ramp (trapezoidal profile) time (s) for a rest-to-rest move of `distance` m:
/// 2 sqrt(d / a_max) when v_max is never reached, else 2 v_max / a_max + (d - v_max^2 / a_max) / v_max.
double ramp_time(double distance, double v_max, double a_max);

/// The conservative heuristic of mav_trajectory_generation (estimateSegmentTimesNfabian, ETH ASL):
/// t = 2 d / v_max * (1 + c v_max / a_max * exp(-2 d / v_max)), c = 6.5 by default.
double nfabian_time(double distance, double v_max, double a_max, double magic = 6.5);

/// One time per consecutive pair of `waypoints` (m), never below `min_time` (s).
std::vector<double> estimate_segment_times(const std::vector<Eigen::Vector3d>& waypoints, double v_max,
                                           double a_max, TimeHeuristic heuristic, double min_time = 0.1);

}  // namespace augplan::trajectory
