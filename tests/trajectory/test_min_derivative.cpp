// Minimum-derivative QP (Richter et al.): closed-form known answers, continuity, analytic cost.
#include <catch2/catch.hpp>
#include <cmath>

#include "augplan/trajectory/min_derivative.hpp"
#include "augplan/trajectory/polynomial.hpp"
#include "augplan/trajectory/segment_times.hpp"

using namespace augplan;
using namespace augplan::trajectory;
using Catch::Matchers::Contains;

namespace {

/// int_0^T |p^(r)(t)|^2 dt by composite Simpson with many steps (numeric reference).
double numeric_cost(const std::vector<PolynomialSegment>& segments, int r) {
  double J = 0.0;
  for (const auto& s : segments) {
    const int n = 2000;
    const double h = s.duration / n;
    double sum = 0.0;
    for (int k = 0; k <= n; ++k) {
      const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      sum += w * evaluate(s, k * h, r).squaredNorm();
    }
    J += sum * h / 3.0;
  }
  return J;
}

std::vector<Vertex> zigzag(int segments, int nd) {
  std::vector<Vertex> v;
  v.push_back(Vertex::rest({0, 0, 1}, nd));
  for (int i = 1; i < segments; ++i) v.push_back(Vertex::waypoint({1.5 * i, (i % 2 ? 1.0 : -0.5), 1.0 + 0.3 * i}));
  v.push_back(Vertex::rest({1.5 * segments, 0.5, 2.0}, nd));
  return v;
}

}  // namespace

TEST_CASE("1-D rest-to-rest minimum snap, one segment: closed-form coefficients", "[trajectory]") {
  // 0 -> 5 m in 5 s: p(t) = 5 (126 s^5 - 420 s^6 + 540 s^7 - 315 s^8 + 70 s^9), s = t / 5.
  const std::vector<Vertex> v = {Vertex::rest({0, 0, 0}, 5), Vertex::rest({5, 0, 0}, 5)};
  const MinDerivativeSolution s = solve_min_derivative(v, {5.0});
  REQUIRE(s.segments.size() == 1);
  const Eigen::MatrixXd& c = s.segments[0].coefficients;
  REQUIRE(c.cols() == 10);
  for (int k = 0; k < 5; ++k) CHECK(std::abs(c(0, k)) < 1e-9);
  CHECK(c(0, 5) == Approx(0.2016).margin(1e-9));
  CHECK(c(0, 6) == Approx(-0.1344).margin(1e-9));
  CHECK(c(0, 7) == Approx(0.03456).margin(1e-9));
  CHECK(c(0, 8) == Approx(-0.004032).margin(1e-9));
  CHECK(c(0, 9) == Approx(0.0001792).margin(1e-9));
  CHECK(c.bottomRows(2).cwiseAbs().maxCoeff() < 1e-12);
  // Fully constrained: nothing is free. Analytic cost = int (p'''')^2 = numeric.
  CHECK(s.free.cols() == 0);
  CHECK(s.cost == Approx(numeric_cost(s.segments, 4)).epsilon(1e-9));
  CHECK(s.segments[0].duration == 5.0);
}

TEST_CASE("minimum snap through waypoints: continuity to snap, interpolation, analytic cost", "[trajectory]") {
  const int nseg = 6;
  const std::vector<Vertex> v = zigzag(nseg, 5);
  const std::vector<double> times = {1.0, 0.4, 2.5, 1.2, 0.7, 3.0};  // uneven on purpose
  const MinDerivativeSolution s = solve_min_derivative(v, times);
  REQUIRE(s.segments.size() == nseg);
  CHECK(s.free.cols() == 4 * (nseg - 1));
  for (int i = 0; i + 1 < nseg; ++i) {
    const auto& a = s.segments[i];
    const auto& b = s.segments[i + 1];
    CHECK((evaluate(a, a.duration) - v[i + 1].fixed.at(0)).norm() < 1e-9);
    CHECK((evaluate(b, 0.0) - v[i + 1].fixed.at(0)).norm() < 1e-9);
    for (int order = 1; order <= 4; ++order) {
      const Eigen::Vector3d ea = evaluate(a, a.duration, order), eb = evaluate(b, 0.0, order);
      INFO("segment " << i << " order " << order);
      CHECK((ea - eb).norm() <= 1e-6 * std::max(1.0, eb.norm()));
    }
  }
  for (int order = 1; order <= 4; ++order) {
    CHECK(evaluate(s.segments.front(), 0.0, order).norm() < 1e-9);
    CHECK(evaluate(s.segments.back(), times.back(), order).norm() < 1e-6);
  }
  CHECK(s.cost == Approx(numeric_cost(s.segments, 4)).epsilon(1e-7));

  // Optimality: the gradient of the cost w.r.t. the free derivatives vanishes, and any
  // perturbation raises the cost.
  const MinDerivativeProblem problem(v, times);
  Eigen::MatrixXd g;
  CHECK(problem.cost(s.free, &g) == Approx(s.cost));
  CHECK(g.cwiseAbs().maxCoeff() < 1e-6 * std::max(1.0, s.cost));
  Eigen::MatrixXd p = s.free;
  p(1, 3) += 0.01;
  CHECK(problem.cost(p) > s.cost);
}

TEST_CASE("minimum jerk / acceleration variants and long trajectories stay well conditioned", "[trajectory]") {
  // Minimum acceleration with degree 3 (cubic spline, clamped): 1-D, 0 -> 1 -> 0 in 1 s + 1 s
  // has zero velocity at the middle by symmetry and cost 2 * 12 = 24 (each half 0->1 rest to rest: 12).
  const PolynomialOptions acc = PolynomialOptions::minimizing(1);  // min velocity, degree 3
  CHECK(acc.degree == 3);
  const PolynomialOptions cubic{2, 3};
  const MinDerivativeSolution s = solve_min_derivative(
      {Vertex::rest({0, 0, 0}, 2), Vertex::waypoint({1, 0, 0}), Vertex::rest({0, 0, 0}, 2)}, {1.0, 1.0}, cubic);
  CHECK(std::abs(evaluate(s.segments[0], 1.0, 1).x()) < 1e-12);
  CHECK(s.cost == Approx(24.0).epsilon(1e-12));

  // 100 segments of very different lengths: still interpolates and is continuous.
  const int n = 100;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= n; ++i) points.emplace_back(0.3 * i + std::sin(i), std::cos(0.7 * i), 0.1 * (i % 7));
  std::vector<Vertex> v;
  v.push_back(Vertex::rest(points.front(), 5));
  for (int i = 1; i < n; ++i) v.push_back(Vertex::waypoint(points[i]));
  v.push_back(Vertex::rest(points.back(), 5));
  const auto times = estimate_segment_times(points, 2.0, 2.0, TimeHeuristic::Ramp, 0.05);
  const MinDerivativeSolution l = solve_min_derivative(v, times);
  double worst = 0.0;
  for (int i = 0; i < n; ++i) worst = std::max(worst, (evaluate(l.segments[i], times[i]) - points[i + 1]).norm());
  CHECK(worst < 1e-8);
  CHECK(l.cost == Approx(numeric_cost(l.segments, 4)).epsilon(1e-6));
}

TEST_CASE("minimum-derivative input errors", "[trajectory]") {
  const std::vector<Vertex> v = {Vertex::rest({0, 0, 0}, 5), Vertex::rest({1, 0, 0}, 5)};
  CHECK_THROWS_WITH(MinDerivativeProblem(v, {1.0, 2.0}), Contains("expected 1 segment times"));
  CHECK_THROWS_WITH(MinDerivativeProblem(v, {0.0}), Contains("positive"));
  CHECK_THROWS_WITH(MinDerivativeProblem({v[0]}, {}), Contains("at least 2 vertices"));
  CHECK_THROWS_WITH(MinDerivativeProblem(v, {1.0}, PolynomialOptions{4, 8}), Contains("degree must be odd"));
  CHECK_THROWS_WITH(MinDerivativeProblem(v, {1.0}, PolynomialOptions{4, 5}), Contains("degree"));
  CHECK_THROWS_WITH(MinDerivativeProblem({Vertex::rest({0, 0, 0}, 7), v[1]}, {1.0}), Contains("fixes derivative 5"));
  // Nothing pins the position: the QP is singular and says so.
  Vertex floating;
  CHECK_THROWS_WITH(solve_min_derivative({floating, floating}, {1.0}), Contains("not positive definite"));
}

TEST_CASE("segment-time heuristics", "[trajectory]") {
  // Ramp: v = 2, a = 1 reaches v_max after 2 m each way; 10 m -> 2 * 2 + 6 / 2 = 7 s.
  CHECK(ramp_time(10.0, 2.0, 1.0) == Approx(7.0));
  CHECK(ramp_time(1.0, 2.0, 1.0) == Approx(2.0));  // triangle: 2 sqrt(1 / 1)
  // Nfabian: 2 d / v (1 + 6.5 v / a e^(-2 d / v)).
  CHECK(nfabian_time(1.0, 1.0, 1.0) == Approx(2.0 * (1.0 + 6.5 * std::exp(-2.0))));
  CHECK(nfabian_time(10.0, 2.0, 1.0) == Approx(10.0 * (1.0 + 13.0 * std::exp(-10.0))));
  const auto t = estimate_segment_times({{0, 0, 0}, {10, 0, 0}, {10, 0, 0}}, 2.0, 1.0, TimeHeuristic::Ramp, 0.1);
  REQUIRE(t.size() == 2);
  CHECK(t[0] == Approx(7.0));
  CHECK(t[1] == 0.1);  // the floor
  CHECK(time_heuristic_from("nfabian") == TimeHeuristic::Nfabian);
  CHECK_THROWS_WITH(time_heuristic_from("fast"), Contains("ramp or nfabian"));
}
