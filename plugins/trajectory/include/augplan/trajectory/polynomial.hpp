// augplan trajectory library — evaluation of piecewise polynomials.
//
// Segments follow augplan::PolynomialSegment: p(t) = sum_k coefficients.col(k) * t^k with t the
// local time (s) in [0, duration], world frame, metres. Internally the library works with
// time-normalised coefficients (s = t / duration in [0, 1]), which keeps the powers of t bounded
// whatever the segment duration; these helpers convert between the two.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "augplan/messages.hpp"

namespace augplan::trajectory {

/// Row vector of the `order`-th derivative of the monomial basis [1, x, ..., x^(n-1)] at x:
/// entry k is k! / (k - order)! * x^(k - order) (0 for k < order).
Eigen::RowVectorXd basis(int n, int order, double x);

/// Position (order 0), velocity (1), ... of one segment at local time t (s), not clamped.
Eigen::Vector3d evaluate(const PolynomialSegment& segment, double t, int order = 0);

/// Segment from time-normalised coefficients c_norm (3 x N, in s = t / duration):
/// coefficient k is divided by duration^k.
PolynomialSegment from_normalized(const Eigen::MatrixXd& c_norm, double duration);

/// Total duration (s) of a sequence of segments.
double total_duration(const std::vector<PolynomialSegment>& segments);

/// Evaluates a sequence of segments at time t (s) since its start, clamped to [0, duration].
Eigen::Vector3d evaluate(const std::vector<PolynomialSegment>& segments, double t, int order = 0);

/// Length (m) of the trajectory, by Simpson integration of |v| with `steps_per_segment` steps.
double arc_length(const std::vector<PolynomialSegment>& segments, int steps_per_segment = 64);

}  // namespace augplan::trajectory
