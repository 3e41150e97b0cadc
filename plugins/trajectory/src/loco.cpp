// loco cost, analytic gradient and L-BFGS driver (Oleynikova et al., IROS 2016).
#include "augplan/trajectory/loco.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>

#include "augplan/trajectory/polynomial.hpp"

namespace augplan::trajectory {

double loco_potential(double d, double eps, double* derivative) {
  if (d < 0.0) {
    if (derivative) *derivative = -1.0;
    return -d + 0.5 * eps;
  }
  if (d <= eps) {
    if (derivative) *derivative = (d - eps) / eps;
    return 0.5 / eps * (d - eps) * (d - eps);
  }
  if (derivative) *derivative = 0.0;
  return 0.0;
}

LocoCost loco_cost(const MinDerivativeProblem& problem, const MapQuery& map, const LocoCostOptions& o,
                   const Eigen::MatrixXd& free, Eigen::MatrixXd* gradient) {
  LocoCost c;
  if (gradient) gradient->setZero(3, problem.num_free());
  Eigen::MatrixXd g_smooth;
  c.smooth = problem.cost(free, gradient ? &g_smooth : nullptr);
  if (gradient) *gradient += o.w_smooth * g_smooth;

  const auto coefficients = problem.normalized_coefficients(free);
  const int n = problem.options().degree + 1;
  const double unknown_cost = o.unknown_potential.value_or(o.epsilon);
  Eigen::MatrixXd dc(3, n);
  Eigen::RowVectorXd b(n), b1(n);
  for (int i = 0; i < problem.num_segments(); ++i) {
    const double T = problem.times()[i];
    const Eigen::MatrixXd& C = coefficients[i];
    const int steps = std::max(1, static_cast<int>(std::ceil(T / o.sample_dt - 1e-9)));
    const double h = T / steps;
    dc.setZero();
    for (int k = 0; k < steps; ++k) {
      const double s = (k + 0.5) / steps;  // midpoint rule
      double power = 1.0;                   // s^j
      b1[0] = 0.0;
      for (int j = 0; j < n; ++j) {
        b[j] = power;
        if (j + 1 < n) b1[j + 1] = (j + 1) * power;
        power *= s;
      }
      const Eigen::Vector3d p = C * b.transpose();
      const Eigen::Vector3d v = C * b1.transpose() / T;
      const double speed = v.norm();
      double potential = 0.0, dpotential = 0.0;
      Eigen::Vector3d grad_d = Eigen::Vector3d::Zero();
      if (const auto sample = map.distance(p)) {
        potential = loco_potential(sample->distance - o.distance_offset, o.epsilon, &dpotential);
        grad_d = sample->gradient;
      } else if (o.unknown_is_occupied) {
        potential = unknown_cost;
      }
      if (potential == 0.0 && dpotential == 0.0) continue;
      c.collision += potential * speed * h;
      if (gradient) {
        // d/dC [c(d(C b)) |C b1 / T|] h = h (c' |v| grad_d b + c v / |v| b1 / T)
        dc.noalias() += (h * dpotential * speed) * grad_d * b;
        if (speed > 1e-12) dc.noalias() += (h * potential / (speed * T)) * v * b1;
      }
    }
    if (gradient) problem.accumulate_gradient(i, o.w_collision * dc, *gradient);
  }

  if (o.goal && o.w_goal > 0.0) {
    const Eigen::Vector3d end = coefficients.back().rowwise().sum();  // s = 1
    const Eigen::Vector3d e = end - *o.goal;
    c.goal = e.squaredNorm();
    if (gradient) {
      const Eigen::MatrixXd dg = (2.0 * o.w_goal) * e * Eigen::RowVectorXd::Ones(n);
      problem.accumulate_gradient(problem.num_segments() - 1, dg, *gradient);
    }
  }
  c.total = o.w_smooth * c.smooth + o.w_collision * c.collision + o.w_goal * c.goal;
  return c;
}

namespace {

struct Objective {
  const MinDerivativeProblem* problem = nullptr;
  const MapQuery* map = nullptr;
  const LocoCostOptions* options = nullptr;
  Eigen::VectorXd scale;  // x = d_P * scale (per flattened entry)
  int evaluations = 0;
  double best = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd best_free;

  Eigen::MatrixXd unscale(const std::vector<double>& x) const {
    Eigen::MatrixXd f(3, problem->num_free());
    for (int i = 0; i < f.size(); ++i) f.data()[i] = x[i] / scale[i];
    return f;
  }
};

double objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  auto& o = *static_cast<Objective*>(data);
  ++o.evaluations;
  const Eigen::MatrixXd f = o.unscale(x);
  Eigen::MatrixXd g;
  const LocoCost c = loco_cost(*o.problem, *o.map, *o.options, f, grad.empty() ? nullptr : &g);
  if (!grad.empty())
    for (int i = 0; i < g.size(); ++i) grad[i] = g.data()[i] / o.scale[i];
  if (c.total < o.best) {
    o.best = c.total;
    o.best_free = f;
  }
  return c.total;
}

}  // namespace

LocoResult optimize_loco(const MinDerivativeProblem& problem, const MapQuery& map, const LocoCostOptions& options,
                         const Eigen::MatrixXd& initial, int max_iterations) {
  LocoResult r;
  r.free = initial;
  r.before = loco_cost(problem, map, options, initial);
  r.after = r.before;
  const int nx = 3 * problem.num_free();
  if (nx == 0 || max_iterations <= 0) return r;

  Objective obj;
  obj.problem = &problem;
  obj.map = &map;
  obj.options = &options;
  obj.scale.resize(nx);
  const auto& times = problem.times();
  for (int i = 0; i < problem.num_free(); ++i) {
    const auto [vertex, order] = problem.free_variable(i);
    // Local time scale: mean duration of the segments touching the vertex.
    double tau = 0.0;
    int count = 0;
    if (vertex > 0) tau += times[vertex - 1], ++count;
    if (vertex < problem.num_segments()) tau += times[vertex], ++count;
    tau /= count;
    for (int a = 0; a < 3; ++a) obj.scale[3 * i + a] = std::pow(tau, order);
  }
  std::vector<double> x(nx);
  for (int i = 0; i < nx; ++i) x[i] = initial.data()[i] * obj.scale[i];

  nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(nx));
  opt.set_min_objective(objective, &obj);
  opt.set_maxeval(max_iterations);
  opt.set_ftol_rel(1e-6);
  opt.set_xtol_rel(1e-7);
  double f = 0.0;
  try {
    const nlopt::result res = opt.optimize(x, f);
    r.message = res == nlopt::MAXEVAL_REACHED ? "iteration limit" : "converged";
  } catch (const nlopt::roundoff_limited&) {
    r.message = "roundoff limited";  // the best point so far is still valid
  } catch (const std::runtime_error& e) {
    // NLOPT_FAILURE: L-BFGS's line search gave up, typically where the cost is not smooth (entering
    // unknown space adds a flat penalty without a gradient). Every evaluated point is a candidate
    // trajectory, so the best one seen is kept (never worse than the start); the caller's hard
    // collision check judges it like any other result.
    r.ok = obj.best_free.size() > 0 && std::isfinite(obj.best);
    r.message = std::string("nlopt: ") + e.what() + (r.ok ? " (kept the best point seen)" : "");
  } catch (const std::exception& e) {
    r.ok = false;
    r.message = std::string("nlopt: ") + e.what();
  }
  r.evaluations = obj.evaluations;
  if (obj.best_free.size() > 0 && obj.best <= r.before.total) r.free = obj.best_free;
  r.after = loco_cost(problem, map, options, r.free);
  return r;
}

}  // namespace augplan::trajectory
