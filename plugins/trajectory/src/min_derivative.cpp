// Closed-form minimum-derivative QP (Richter, Bry & Roy 2013), see min_derivative.hpp.
#include "augplan/trajectory/min_derivative.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

#include "augplan/trajectory/polynomial.hpp"
#include "banded_cholesky.hpp"

namespace augplan::trajectory {

void PolynomialOptions::validate() const {
  if (derivative < 1 || derivative > 8)
    throw std::invalid_argument("derivative must be in [1, 8], got " + std::to_string(derivative));
  if (degree % 2 == 0 || degree < 2 * derivative - 1 || degree > 19)
    throw std::invalid_argument("degree must be odd, at least 2 * derivative - 1 and at most 19, got " +
                                std::to_string(degree));
}

Vertex Vertex::waypoint(const Eigen::Vector3d& p) {
  Vertex v;
  v.fixed[0] = p;
  return v;
}

Vertex Vertex::rest(const Eigen::Vector3d& p, int count) {
  Vertex v;
  v.fixed[0] = p;
  for (int j = 1; j < count; ++j) v.fixed[j] = Eigen::Vector3d::Zero();
  return v;
}

Vertex Vertex::state(const Eigen::Vector3d& p, const Eigen::Vector3d& vel, const Eigen::Vector3d& acc, int count,
                     bool higher_free) {
  Vertex v;
  v.fixed[0] = p;
  if (count > 1) v.fixed[1] = vel;
  if (count > 2) v.fixed[2] = acc;
  if (!higher_free)
    for (int j = 3; j < count; ++j) v.fixed[j] = Eigen::Vector3d::Zero();
  return v;
}

MinDerivativeProblem::MinDerivativeProblem(std::vector<Vertex> vertices, std::vector<double> times,
                                           PolynomialOptions options)
    : vertices_(std::move(vertices)), times_(std::move(times)), options_(options) {
  options_.validate();
  if (vertices_.size() < 2) throw std::invalid_argument("a trajectory needs at least 2 vertices");
  if (times_.size() + 1 != vertices_.size())
    throw std::invalid_argument("expected " + std::to_string(vertices_.size() - 1) + " segment times, got " +
                                std::to_string(times_.size()));
  for (double t : times_)
    if (!(t > 0.0) || !std::isfinite(t)) throw std::invalid_argument("segment times must be positive and finite");
  const int n = options_.degree + 1, d = nd(), r = options_.derivative;

  // Endpoint derivatives in normalised time: rows 0 .. d-1 at s = 0, d .. 2d-1 at s = 1.
  Eigen::MatrixXd A(n, n);
  for (int j = 0; j < d; ++j) {
    A.row(j) = basis(n, j, 0.0);
    A.row(d + j) = basis(n, j, 1.0);
  }
  A_inv_ = A.fullPivLu().inverse();
  // Q_kl = int_0^1 (k!/(k-r)!) (l!/(l-r)!) s^(k+l-2r) ds.
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(n, n);
  auto falling = [r](int k) {
    double f = 1.0;
    for (int j = 0; j < r; ++j) f *= static_cast<double>(k - j);
    return f;
  };
  for (int k = r; k < n; ++k)
    for (int l = r; l < n; ++l) Q(k, l) = falling(k) * falling(l) / static_cast<double>(k + l - 2 * r + 1);
  H_norm_ = A_inv_.transpose() * Q * A_inv_;

  const int total = num_vertices() * d;
  fixed_ = Eigen::MatrixXd::Zero(3, total);
  free_of_.assign(total, -1);
  for (int v = 0; v < num_vertices(); ++v) {
    for (const auto& [order, value] : vertices_[v].fixed) {
      if (order < 0 || order >= d)
        throw std::invalid_argument("vertex " + std::to_string(v) + " fixes derivative " + std::to_string(order) +
                                    ", outside 0 .. " + std::to_string(d - 1) + " for degree " +
                                    std::to_string(options_.degree));
      if (!value.allFinite()) throw std::invalid_argument("vertex " + std::to_string(v) + " has a non-finite value");
    }
    for (int j = 0; j < d; ++j) {
      const auto it = vertices_[v].fixed.find(j);
      if (it != vertices_[v].fixed.end()) {
        fixed_.col(v * d + j) = it->second;
      } else {
        free_of_[v * d + j] = static_cast<int>(free_index_.size());
        free_index_.push_back(v * d + j);
      }
    }
  }
}

std::pair<int, int> MinDerivativeProblem::free_variable(int i) const {
  const int g = free_index_.at(i);
  return {g / nd(), g % nd()};
}



Eigen::VectorXd MinDerivativeProblem::time_powers(int i) const {
  const int d = nd();
  Eigen::VectorXd s(2 * d);
  double scale = 1.0;  // T^j: time units -> normalised units for derivative j
  for (int j = 0; j < d; ++j) {
    s[j] = s[d + j] = scale;
    scale *= times_[i];
  }
  return s;
}

Eigen::MatrixXd MinDerivativeProblem::coefficient_map(int i) const {
  return A_inv_ * time_powers(i).asDiagonal();
}

Eigen::MatrixXd MinDerivativeProblem::segment_hessian(int i) const {
  const Eigen::VectorXd s = time_powers(i);
  return std::pow(times_[i], 1 - 2 * options_.derivative) * (s.asDiagonal() * H_norm_ * s.asDiagonal());
}

Eigen::MatrixXd MinDerivativeProblem::solve() const {
  const int d = nd(), np = num_free();
  detail::Band band(np, 2 * d - 1);  // a segment couples its two vertices only
  detail::Rhs rhs = detail::Rhs::Zero(np, 3);
  const int r = options_.derivative;
  for (int i = 0; i < num_segments(); ++i) {
    const Eigen::VectorXd s = time_powers(i);
    const double f = std::pow(times_[i], 1 - 2 * r);
    const int base = i * d;
    for (int a = 0; a < 2 * d; ++a) {
      const int fa = free_of_[base + a];
      if (fa < 0) continue;
      for (int b = 0; b < 2 * d; ++b) {
        const int fb = free_of_[base + b];
        const double R = f * s[a] * s[b] * H_norm_(a, b);  // R_i(a, b)
        if (fb < 0)
          rhs.row(fa) -= R * fixed_.col(base + b).transpose();
        else if (fb <= fa)
          band(fa, fb) += R;
      }
    }
  }
  if (np > 0 && !detail::banded_cholesky_solve(band, rhs))
    throw std::runtime_error("minimum-derivative QP is not positive definite (is every position pinned?)");
  return rhs.transpose();
}

Eigen::MatrixXd MinDerivativeProblem::vertex_derivatives(const Eigen::MatrixXd& free) const {
  if (free.rows() != 3 || free.cols() != num_free())
    throw std::invalid_argument("free derivatives must be 3 x " + std::to_string(num_free()));
  Eigen::MatrixXd all = fixed_;
  for (int i = 0; i < num_free(); ++i) all.col(free_index_[i]) = free.col(i);
  return all;
}

Eigen::MatrixXd MinDerivativeProblem::free_from(const Eigen::MatrixXd& all) const {
  if (all.rows() != 3 || all.cols() != fixed_.cols())
    throw std::invalid_argument("vertex derivatives must be 3 x " + std::to_string(fixed_.cols()));
  Eigen::MatrixXd free(3, num_free());
  for (int i = 0; i < num_free(); ++i) free.col(i) = all.col(free_index_[i]);
  return free;
}

double MinDerivativeProblem::cost(const Eigen::MatrixXd& free, Eigen::MatrixXd* gradient) const {
  const Eigen::MatrixXd all = vertex_derivatives(free);
  const int d = nd();
  if (gradient) gradient->setZero(3, num_free());
  double J = 0.0;
  for (int i = 0; i < num_segments(); ++i) {
    const Eigen::MatrixXd R = segment_hessian(i);
    const auto di = all.middleCols(i * d, 2 * d);
    const Eigen::MatrixXd Rd = di * R;  // 3 x 2d (R symmetric)
    J += (Rd.array() * di.array()).sum();
    if (gradient)
      for (int a = 0; a < 2 * d; ++a)
        if (const int f = free_of_[i * d + a]; f >= 0) gradient->col(f) += 2.0 * Rd.col(a);
  }
  return J;
}

std::vector<Eigen::MatrixXd> MinDerivativeProblem::normalized_coefficients(const Eigen::MatrixXd& free) const {
  const Eigen::MatrixXd all = vertex_derivatives(free);
  const int d = nd();
  std::vector<Eigen::MatrixXd> out;
  out.reserve(num_segments());
  for (int i = 0; i < num_segments(); ++i)
    out.push_back((all.middleCols(i * d, 2 * d) * time_powers(i).asDiagonal()) * A_inv_.transpose());
  return out;
}

std::vector<PolynomialSegment> MinDerivativeProblem::segments(const Eigen::MatrixXd& free) const {
  const auto c = normalized_coefficients(free);
  std::vector<PolynomialSegment> out;
  out.reserve(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) out.push_back(from_normalized(c[i], times_[i]));
  return out;
}

void MinDerivativeProblem::accumulate_gradient(int i, const Eigen::MatrixXd& d_coefficients,
                                               Eigen::MatrixXd& gradient) const {
  const int d = nd();
  const Eigen::MatrixXd g = (d_coefficients * A_inv_) * time_powers(i).asDiagonal();  // 3 x 2d
  for (int a = 0; a < 2 * d; ++a)
    if (const int f = free_of_[i * d + a]; f >= 0) gradient.col(f) += g.col(a);
}

MinDerivativeSolution solve_min_derivative(const std::vector<Vertex>& vertices, const std::vector<double>& times,
                                           const PolynomialOptions& options) {
  const MinDerivativeProblem problem(vertices, times, options);
  MinDerivativeSolution s;
  s.free = problem.solve();
  s.segments = problem.segments(s.free);
  s.cost = problem.cost(s.free);
  return s;
}

}  // namespace augplan::trajectory
