// augplan trajectory library — "loco": Oleynikova, Burri, Taylor, Nieto, Siegwart, Galceran,
// "Continuous-time trajectory optimization for online UAV replanning", IROS 2016.
//
// Optimises the free vertex derivatives d_P of a MinDerivativeProblem for
//   J = w_d J_smooth + w_c J_collision + w_g J_goal
//   J_smooth    = sum_axes d^T R d (the Richter et al. cost)
//   J_collision = sum over samples t_k of c(d(p(t_k))) |v(t_k)| dt (arc-length weighted potential)
//   J_goal      = |p(t_end) - goal|^2 (only when the end position is left free)
// with the potential of CHOMP (Zucker et al., IJRR 2013) used by the paper, eps = radius + margin:
//   c(d) = -d + eps / 2 (d < 0);  (d - eps)^2 / (2 eps) (0 <= d <= eps);  0 (d > eps).
// The gradient is analytic: the ESDF gradient (DistanceSample::gradient) and the velocity term,
// chained through the polynomial basis and the linear map d_P -> coefficients. Solver: NLopt's
// L-BFGS (LD_LBFGS), a quasi-Newton method from a maintained library packaged by Debian.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "augplan/map_query.hpp"
#include "augplan/trajectory/min_derivative.hpp"

namespace augplan::trajectory {

struct LocoCostOptions {
  double w_smooth = 0.1;          // w_d
  double w_collision = 10.0;      // w_c
  double w_goal = 0.0;            // w_g
  double epsilon = 1.0;           // m, potential support (collision_radius + potential_margin)
  /// Subtracted from the map distance before the potential. 0 here (eps already contains the
  /// radius); the ETH reference code uses the robot radius with eps = margin.
  double distance_offset = 0.0;
  double sample_dt = 0.1;         // s, collision-cost step (each segment uses ceil(T / dt) midpoints)
  bool unknown_is_occupied = true;
  /// Potential charged where distance() has no answer (and unknown_is_occupied): by default
  /// eps, i.e. as deep inside as c(-eps / 2).
  std::optional<double> unknown_potential;
  std::optional<Eigen::Vector3d> goal;  // target of J_goal
};

/// The CHOMP potential and its derivative dc/dd.
double loco_potential(double distance, double epsilon, double* derivative = nullptr);

struct LocoCost {
  double total = 0.0;
  double smooth = 0.0, collision = 0.0, goal = 0.0;  // unweighted terms
};

/// J and (optionally) dJ/dd_P of the free derivatives `free` (3 x num_free).
LocoCost loco_cost(const MinDerivativeProblem& problem, const MapQuery& map, const LocoCostOptions& options,
                   const Eigen::MatrixXd& free, Eigen::MatrixXd* gradient = nullptr);

struct LocoResult {
  Eigen::MatrixXd free;  // optimised d_P
  LocoCost before, after;
  int evaluations = 0;
  bool ok = true;  // false when the solver failed outright (free is then the best point seen)
  std::string message;
};

/// Runs L-BFGS from `initial` (normally problem.solve()) for at most `max_iterations`
/// evaluations. Variables are scaled by the local segment time (order j by T^j) for conditioning.
LocoResult optimize_loco(const MinDerivativeProblem& problem, const MapQuery& map, const LocoCostOptions& options,
                         const Eigen::MatrixXd& initial, int max_iterations = 100);

}  // namespace augplan::trajectory
