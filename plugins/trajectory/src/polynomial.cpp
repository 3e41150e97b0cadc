// Evaluation helpers for piecewise polynomials.
#include "augplan/trajectory/polynomial.hpp"

#include <algorithm>
#include <cmath>

namespace augplan::trajectory {

Eigen::RowVectorXd basis(int n, int order, double x) {
  Eigen::RowVectorXd b = Eigen::RowVectorXd::Zero(n);
  double power = 1.0;  // x^(k - order)
  for (int k = order; k < n; ++k) {
    double factor = 1.0;
    for (int j = 0; j < order; ++j) factor *= static_cast<double>(k - j);
    b[k] = factor * power;
    power *= x;
  }
  return b;
}

Eigen::Vector3d evaluate(const PolynomialSegment& segment, double t, int order) {
  const int n = static_cast<int>(segment.coefficients.cols());
  return segment.coefficients * basis(n, order, t).transpose();
}

PolynomialSegment from_normalized(const Eigen::MatrixXd& c_norm, double duration) {
  PolynomialSegment s;
  s.duration = duration;
  s.coefficients = c_norm;
  double scale = 1.0;
  for (int k = 0; k < c_norm.cols(); ++k) {
    s.coefficients.col(k) *= scale;
    scale /= duration;
  }
  return s;
}

double total_duration(const std::vector<PolynomialSegment>& segments) {
  double total = 0.0;
  for (const auto& s : segments) total += s.duration;
  return total;
}

Eigen::Vector3d evaluate(const std::vector<PolynomialSegment>& segments, double t, int order) {
  if (segments.empty()) return Eigen::Vector3d::Zero();
  t = std::max(t, 0.0);
  std::size_t i = 0;
  while (i + 1 < segments.size() && t > segments[i].duration) {
    t -= segments[i].duration;
    ++i;
  }
  return evaluate(segments[i], std::min(t, segments[i].duration), order);
}

double arc_length(const std::vector<PolynomialSegment>& segments, int steps_per_segment) {
  const int n = std::max(2, steps_per_segment + steps_per_segment % 2);
  double total = 0.0;
  for (const auto& s : segments) {
    const double h = s.duration / n;
    double sum = 0.0;
    for (int k = 0; k <= n; ++k) {
      const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      sum += w * evaluate(s, k * h, 1).norm();
    }
    total += sum * h / 3.0;
  }
  return total;
}

}  // namespace augplan::trajectory
