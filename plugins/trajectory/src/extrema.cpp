// Exact maxima of |p^(m)| from the roots of d/ds |p^(m)|^2 (companion-matrix eigenvalues).
#include "augplan/trajectory/extrema.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>

namespace augplan::trajectory {
namespace {

/// Eigenvalues of the companion matrix of sum_k c[k] x^k, leading negligible terms dropped.
Eigen::VectorXcd companion_eigenvalues(const Eigen::VectorXd& c) {
  const double scale = c.cwiseAbs().maxCoeff();
  int n = static_cast<int>(c.size()) - 1;
  while (n > 0 && std::abs(c[n]) <= 1e-14 * scale) --n;
  if (n <= 0 || scale == 0.0) return {};
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
  for (int i = 1; i < n; ++i) C(i, i - 1) = 1.0;
  for (int i = 0; i < n; ++i) C(i, n - 1) = -c[i] / c[n];
  return Eigen::EigenSolver<Eigen::MatrixXd>(C, false).eigenvalues();
}

Eigen::VectorXd multiply(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  Eigen::VectorXd r = Eigen::VectorXd::Zero(a.size() + b.size() - 1);
  for (int i = 0; i < a.size(); ++i) r.segment(i, b.size()) += a[i] * b;
  return r;
}

double horner(const Eigen::VectorXd& c, double x) {
  double r = 0.0;
  for (int k = static_cast<int>(c.size()) - 1; k >= 0; --k) r = r * x + c[k];
  return r;
}

}  // namespace

std::vector<double> real_roots(const Eigen::VectorXd& coefficients, double lo, double hi) {
  std::vector<double> roots;
  const Eigen::VectorXcd ev = companion_eigenvalues(coefficients);
  for (int i = 0; i < ev.size(); ++i) {
    const double re = ev[i].real();
    if (std::abs(ev[i].imag()) <= 1e-7 * (1.0 + std::abs(re)) && re >= lo && re <= hi) roots.push_back(re);
  }
  std::sort(roots.begin(), roots.end());
  return roots;
}

MagnitudeMax max_magnitude(const std::vector<PolynomialSegment>& segments, int order) {
  MagnitudeMax best;
  double t0 = 0.0;
  for (const auto& seg : segments) {
    const double T = seg.duration;
    const int n = static_cast<int>(seg.coefficients.cols());
    if (n > order && T > 0.0) {
      // q = d^m/ds^m of the normalised polynomial; |p^(m)(t)| = |q(s)| / T^m.
      const int nq = n - order;
      Eigen::MatrixXd q(3, nq);
      for (int k = 0; k < nq; ++k) {
        double f = std::pow(T, k + order);
        for (int j = 1; j <= order; ++j) f *= static_cast<double>(k + j);
        q.col(k) = seg.coefficients.col(k + order) * f;
      }
      Eigen::VectorXd f = Eigen::VectorXd::Zero(2 * nq - 1);
      for (int a = 0; a < 3; ++a) f += multiply(q.row(a).transpose(), q.row(a).transpose());
      std::vector<double> candidates = {0.0, 1.0};
      if (f.size() > 1) {
        Eigen::VectorXd df(f.size() - 1);
        for (int k = 1; k < f.size(); ++k) df[k - 1] = k * f[k];
        // Every eigenvalue's real part in range is a candidate: a spurious one only costs an
        // evaluation, while a double root with round-off imaginary part must not be missed.
        const Eigen::VectorXcd ev = companion_eigenvalues(df);
        for (int i = 0; i < ev.size(); ++i)
          if (ev[i].real() > 0.0 && ev[i].real() < 1.0) candidates.push_back(ev[i].real());
      }
      for (double s : candidates) {
        const double v = std::sqrt(std::max(0.0, horner(f, s))) / std::pow(T, order);
        if (v > best.value) best = {v, t0 + s * T};
      }
    }
    t0 += T;
  }
  return best;
}

double time_scale_for_limits(const std::vector<PolynomialSegment>& segments, double v_max, double a_max) {
  const double v = max_magnitude(segments, 1).value, a = max_magnitude(segments, 2).value;
  return std::max({1.0, v / v_max, std::sqrt(a / a_max)});
}

std::vector<PolynomialSegment> stretch_time(const std::vector<PolynomialSegment>& segments, double k) {
  std::vector<PolynomialSegment> out = segments;
  for (auto& s : out) {
    s.duration *= k;
    double f = 1.0;
    for (int j = 0; j < s.coefficients.cols(); ++j) {
      s.coefficients.col(j) *= f;
      f /= k;
    }
  }
  return out;
}

}  // namespace augplan::trajectory
