// Exact speed / acceleration maxima from polynomial roots, and time scaling to limits.
#include <catch2/catch.hpp>
#include <cmath>

#include "augplan/trajectory/extrema.hpp"
#include "augplan/trajectory/min_derivative.hpp"
#include "augplan/trajectory/polynomial.hpp"

using namespace augplan;
using namespace augplan::trajectory;

namespace {

MagnitudeMax sampled_max(const std::vector<PolynomialSegment>& segments, int order, int samples) {
  MagnitudeMax m;
  const double T = total_duration(segments);
  for (int k = 0; k <= samples; ++k) {
    const double t = T * k / samples;
    const double v = evaluate(segments, t, order).norm();
    if (v > m.value) m = {v, t};
  }
  return m;
}

}  // namespace

TEST_CASE("real roots of a polynomial", "[trajectory]") {
  // (x - 0.2)(x - 0.5)(x - 3)(x^2 + 1) = x^5 - 3.7 x^4 + 3.2 x^3 - 4 x^2 + 2.2 x - 0.3
  Eigen::VectorXd c(6);
  c << -0.3, 2.2, -4.0, 3.2, -3.7, 1.0;
  const auto r = real_roots(c, 0.0, 1.0);
  REQUIRE(r.size() == 2);
  CHECK(r[0] == Approx(0.2).margin(1e-12));
  CHECK(r[1] == Approx(0.5).margin(1e-12));
  CHECK(real_roots(c, -10, 10).size() == 3);
  // Negligible leading coefficients are dropped: 1e-20 x^3 + x - 0.25.
  Eigen::VectorXd d(4);
  d << -0.25, 1.0, 0.0, 1e-20;
  REQUIRE(real_roots(d, 0, 1).size() == 1);
  CHECK(real_roots(d, 0, 1)[0] == Approx(0.25));
}

TEST_CASE("max speed and acceleration: closed form and dense sampling", "[trajectory]") {
  // Rest-to-rest 0 -> 5 m in 5 s: v = 630 s^4 (1 - s)^4 (5 m / 5 s), maximal at s = 1/2: 630 / 256.
  const auto one = solve_min_derivative({Vertex::rest({0, 0, 0}, 5), Vertex::rest({5, 0, 0}, 5)}, {5.0}).segments;
  const MagnitudeMax v = max_magnitude(one, 1);
  CHECK(v.value == Approx(630.0 / 256.0).epsilon(1e-12));
  CHECK(v.time == Approx(2.5).margin(1e-6));
  // a(s) = 2520 s^3 (1 - s)^3 (1 - 2 s) / 5 m/s^2, extremal at s = (1 -+ 1/sqrt(7)) / 2.
  const double s = 0.5 * (1.0 - 1.0 / std::sqrt(7.0));
  const double a_exact = 2520.0 * std::pow(s * (1 - s), 3) * (1 - 2 * s) / 5.0;
  CHECK(max_magnitude(one, 2).value == Approx(a_exact).epsilon(1e-10));

  // 3-D, several segments: the roots find the true maximum, never below dense sampling.
  std::vector<Vertex> vs = {Vertex::rest({0, 0, 0}, 5), Vertex::waypoint({2, 1, 0.5}), Vertex::waypoint({3, -1, 1}),
                            Vertex::waypoint({5, 0, 1.5}), Vertex::rest({6, 2, 1}, 5)};
  const auto segs = solve_min_derivative(vs, {1.5, 1.0, 1.7, 1.2}).segments;
  for (int order = 1; order <= 3; ++order) {
    const MagnitudeMax exact = max_magnitude(segs, order), sampled = sampled_max(segs, order, 200000);
    INFO("order " << order);
    CHECK(exact.value >= sampled.value - 1e-12);
    CHECK(exact.value == Approx(sampled.value).epsilon(1e-7));
    CHECK(exact.time == Approx(sampled.time).margin(1e-3));
  }
}

TEST_CASE("time scaling meets speed and acceleration limits", "[trajectory]") {
  const auto one = solve_min_derivative({Vertex::rest({0, 0, 0}, 5), Vertex::rest({5, 0, 0}, 5)}, {5.0}).segments;
  const double a = max_magnitude(one, 2).value;
  // Speed binds: k = 2.4609375 / 1.
  CHECK(time_scale_for_limits(one, 1.0, 100.0) == Approx(630.0 / 256.0));
  // Acceleration binds: k = sqrt(a / a_max).
  CHECK(time_scale_for_limits(one, 100.0, a / 4.0) == Approx(2.0));
  CHECK(time_scale_for_limits(one, 100.0, 100.0) == 1.0);
  const auto slow = stretch_time(one, 630.0 / 256.0);
  CHECK(slow[0].duration == Approx(5.0 * 630.0 / 256.0));
  CHECK(max_magnitude(slow, 1).value == Approx(1.0));
  CHECK((evaluate(slow, total_duration(slow)) - Eigen::Vector3d(5, 0, 0)).norm() < 1e-9);
}
