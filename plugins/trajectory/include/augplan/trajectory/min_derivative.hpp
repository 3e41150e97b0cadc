// augplan trajectory library — minimum-derivative piecewise polynomials (Richter, Bry & Roy,
// "Polynomial Trajectory Planning for Aggressive Quadrotor Flight in Dense Indoor Environments",
// ISRR 2013), solved in closed form as an unconstrained QP over the vertex derivatives.
//
// Formulation (per axis, all axes share the matrices):
//  * A segment of degree D = N - 1 is written in normalised time s = t / T, s in [0, 1].
//  * Each vertex carries the derivatives 0 .. n_d - 1 (n_d = N / 2) in time units (m, m/s, ...).
//    A segment's coefficients are c = A^-1 S d, with d its two vertices' derivatives, S =
//    diag(T^j) (time -> normalised units) and A the constant endpoint-derivative map in s.
//  * Its cost int_0^T |p^(r)(t)|^2 dt = T^(1 - 2r) d^T S A^-T Q A^-1 S d, Q the closed-form
//    Hessian in s, so the whole cost is d^T R d with R banded (neighbouring vertices only).
//  * Fixed derivatives d_F (positions, boundary states) and free ones d_P: the optimum solves
//    R_PP d_P = -R_PF d_F, a banded symmetric positive definite system (Cholesky after Jacobi
//    scaling). Normalised time plus the scaling keeps it well conditioned for any T.
#pragma once

#include <Eigen/Core>
#include <map>
#include <vector>

#include "augplan/messages.hpp"

namespace augplan::trajectory {

/// Polynomial family: minimise the integral of the squared `derivative`-th derivative with
/// segments of odd `degree` (>= 2 * derivative - 1); each vertex has (degree + 1) / 2 derivatives.
struct PolynomialOptions {
  int derivative = 4;  // 4 = snap
  int degree = 9;
  /// Degree 2r + 1 for derivative r (the usual choice: 9 for snap).
  static PolynomialOptions minimizing(int derivative) { return {derivative, 2 * derivative + 1}; }
  int derivatives_per_vertex() const { return (degree + 1) / 2; }
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// Constraints on one vertex: derivative order -> fixed value (world frame, m / s^order).
/// Orders not listed are free (optimised).
struct Vertex {
  std::map<int, Eigen::Vector3d> fixed;

  /// Interior waypoint: position fixed, all other derivatives free.
  static Vertex waypoint(const Eigen::Vector3d& p);
  /// Start/end at rest: position fixed, derivatives 1 .. count - 1 fixed to zero.
  static Vertex rest(const Eigen::Vector3d& p, int count);
  /// A given state: position, velocity, acceleration fixed, derivatives 3 .. count - 1 zero
  /// (`higher_free`: left free instead).
  static Vertex state(const Eigen::Vector3d& p, const Eigen::Vector3d& v, const Eigen::Vector3d& a, int count,
                      bool higher_free = false);
};

/// The QP of one vertex sequence with fixed segment times. Immutable after construction;
/// every method is const. Free derivatives are indexed in vertex-major order (vertex 0's free
/// orders first) and stored as a 3 x num_free() matrix (one row per axis).
class MinDerivativeProblem {
 public:
  /// `times` (s, > 0) has one entry per segment = vertices.size() - 1. Throws
  /// std::invalid_argument for inconsistent input.
  MinDerivativeProblem(std::vector<Vertex> vertices, std::vector<double> times, PolynomialOptions options = {});

  const PolynomialOptions& options() const { return options_; }
  const std::vector<double>& times() const { return times_; }
  int num_segments() const { return static_cast<int>(times_.size()); }
  int num_vertices() const { return num_segments() + 1; }
  int num_free() const { return static_cast<int>(free_index_.size()); }
  /// (vertex, order) of free variable i.
  std::pair<int, int> free_variable(int i) const;

  /// The optimum d_P of the smoothness cost (3 x num_free()). Throws std::runtime_error when
  /// R_PP is not positive definite (e.g. nothing fixes the position).
  Eigen::MatrixXd solve() const;

  /// Smoothness cost sum_axes d^T R d and (optionally) its gradient with respect to d_P.
  double cost(const Eigen::MatrixXd& free, Eigen::MatrixXd* gradient = nullptr) const;

  /// The free part of a full vertex-derivative matrix (e.g. another problem's solution over
  /// the same vertices and times): 3 x num_free().
  Eigen::MatrixXd free_from(const Eigen::MatrixXd& all_derivatives) const;
  /// All vertex derivatives, 3 x (num_vertices() * n_d), vertex-major.
  Eigen::MatrixXd vertex_derivatives(const Eigen::MatrixXd& free) const;
  /// Time-normalised coefficients (3 x N) of every segment.
  std::vector<Eigen::MatrixXd> normalized_coefficients(const Eigen::MatrixXd& free) const;
  /// Segments in local time (augplan::PolynomialSegment convention).
  std::vector<PolynomialSegment> segments(const Eigen::MatrixXd& free) const;

  /// Chain rule for costs defined on coefficients: given dJ/dc_norm of segment `i` (3 x N),
  /// adds dJ/dd_P to `gradient` (3 x num_free()).
  void accumulate_gradient(int i, const Eigen::MatrixXd& d_coefficients, Eigen::MatrixXd& gradient) const;

  /// A^-1 S_i: vertex derivatives of segment i (2 n_d) -> normalised coefficients (N).
  Eigen::MatrixXd coefficient_map(int i) const;
  /// R_i (2 n_d x 2 n_d) of segment i in time units: cost_i = sum_axes d_i^T R_i d_i.
  Eigen::MatrixXd segment_hessian(int i) const;

 private:
  int nd() const { return options_.derivatives_per_vertex(); }
  /// diag(S_i): T_i^j for the derivatives j of both vertices.
  Eigen::VectorXd time_powers(int i) const;

  std::vector<Vertex> vertices_;
  std::vector<double> times_;
  PolynomialOptions options_;
  Eigen::MatrixXd A_inv_;    // N x N, normalised endpoint derivatives -> coefficients
  Eigen::MatrixXd H_norm_;   // A^-T Q A^-1 in normalised units
  Eigen::MatrixXd fixed_;    // 3 x (num_vertices * n_d), zero where free
  std::vector<int> free_of_; // global index -> free index or -1
  std::vector<int> free_index_;  // free index -> global index
};

/// Result of solve_min_derivative().
struct MinDerivativeSolution {
  std::vector<PolynomialSegment> segments;
  Eigen::MatrixXd free;  // optimal d_P (3 x num_free)
  double cost = 0.0;     // analytic integral of the squared derivative, summed over axes
};

/// Builds and solves the QP in one call.
MinDerivativeSolution solve_min_derivative(const std::vector<Vertex>& vertices, const std::vector<double>& times,
                                           const PolynomialOptions& options = {});

}  // namespace augplan::trajectory
