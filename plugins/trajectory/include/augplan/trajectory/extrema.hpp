// augplan trajectory library — exact extrema of derivative magnitudes, time scaling.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "augplan/messages.hpp"

namespace augplan::trajectory {

/// Real roots in [lo, hi] of sum_k coefficients[k] x^k (eigenvalues of the companion matrix;
/// leading coefficients below 1e-14 of the largest are dropped). Sorted ascending.
std::vector<double> real_roots(const Eigen::VectorXd& coefficients, double lo, double hi);

struct MagnitudeMax {
  double value = 0.0;  // max over the trajectory of |p^(order)(t)| (m/s^order)
  double time = 0.0;   // s since trajectory start where it is reached
};

/// Exact maximum of |p^(order)| over all segments: the candidates are the segment ends and the
/// real roots of d/dt |p^(order)(t)|^2 (a polynomial), found per segment in normalised time.
MagnitudeMax max_magnitude(const std::vector<PolynomialSegment>& segments, int order);

/// Factor k >= 1 by which stretching every segment time brings max speed to <= v_max and max
/// acceleration to <= a_max (speed scales with 1/k, acceleration with 1/k^2); 1 when within limits.
double time_scale_for_limits(const std::vector<PolynomialSegment>& segments, double v_max, double a_max);

/// The same trajectory shape flown `k` times slower: durations * k, coefficient j / k^j.
std::vector<PolynomialSegment> stretch_time(const std::vector<PolynomialSegment>& segments, double k);

}  // namespace augplan::trajectory
