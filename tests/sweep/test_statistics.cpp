// augplan collect: the statistics of the online layout — the Wilson score interval of a success
// rate and the exact McNemar test of paired outcomes — against values computed by hand (exact
// binomial sums; the interval with 40-digit arithmetic).
#include <catch2/catch.hpp>

#include <stdexcept>

#include "statistics.hpp"

using namespace augplan::sweep;

TEST_CASE("wilson_interval: the 95 % Wilson score interval", "[sweep][statistics]") {
  // 7/10: centre (0.7 + 0.19207) / 1.38415 = 0.64450, half-width 0.24771.
  const Interval a = wilson_interval(7, 10);
  CHECK(a.lo == Approx(0.3968).margin(5e-5));
  CHECK(a.hi == Approx(0.8922).margin(5e-5));
  CHECK(a.lo == Approx(0.39677815).epsilon(1e-7));
  CHECK(a.hi == Approx(0.89220873).epsilon(1e-7));

  // No successes: the lower bound is 0 exactly, the upper z²/(n + z²) = 0.4345.
  const Interval none = wilson_interval(0, 5);
  CHECK(none.lo == 0.0);
  CHECK(none.hi == Approx(0.4345).margin(5e-5));
  CHECK(none.hi == Approx(0.43448246).epsilon(1e-7));

  // All successes: the mirror image, the upper bound 1 exactly.
  const Interval all = wilson_interval(10, 10);
  CHECK(all.hi == 1.0);
  CHECK(all.lo == Approx(0.7225).margin(5e-5));
  const Interval all5 = wilson_interval(5, 5);
  CHECK(all5.lo == Approx(1.0 - none.hi).epsilon(1e-12));

  // Symmetric in successes and failures; nothing known without trials.
  const Interval b = wilson_interval(3, 10);
  CHECK(b.lo == Approx(1.0 - a.hi).epsilon(1e-12));
  CHECK(b.hi == Approx(1.0 - a.lo).epsilon(1e-12));
  const Interval empty = wilson_interval(0, 0);
  CHECK(empty.lo == 0.0);
  CHECK(empty.hi == 1.0);

  // z = 0: the point estimate.
  const Interval point = wilson_interval(7, 10, 0.0);
  CHECK(point.lo == Approx(0.7));
  CHECK(point.hi == Approx(0.7));

  CHECK_THROWS_AS(wilson_interval(11, 10), std::invalid_argument);
  CHECK_THROWS_AS(wilson_interval(-1, 10), std::invalid_argument);
  CHECK_THROWS_AS(wilson_interval(0, -1), std::invalid_argument);
  CHECK_THROWS_AS(wilson_interval(1, 2, -1.0), std::invalid_argument);
}

TEST_CASE("mcnemar_exact_p: two-sided exact binomial test of the discordant pairs", "[sweep][statistics]") {
  CHECK(mcnemar_exact_p(0, 5) == Approx(0.0625).epsilon(1e-12));          // 2 · 1/32
  CHECK(mcnemar_exact_p(1, 9) == Approx(0.021484375).epsilon(1e-12));     // 2 · (1 + 10)/1024
  CHECK(mcnemar_exact_p(9, 1) == Approx(0.021484375).epsilon(1e-12));     // symmetric
  CHECK(mcnemar_exact_p(2, 8) == Approx(0.109375).epsilon(1e-12));        // 2 · (1 + 10 + 45)/1024
  CHECK(mcnemar_exact_p(3, 3) == 1.0);                                    // capped at 1
  CHECK(mcnemar_exact_p(0, 0) == 1.0);                                    // no discordant pair
  CHECK(mcnemar_exact_p(0, 1) == 1.0);
  // Larger samples (exact rational sums): lgamma plus the downward recurrence keeps ~1e-12.
  CHECK(mcnemar_exact_p(10, 30) == Approx(0.0022214337732293643).epsilon(1e-10));
  const double large = mcnemar_exact_p(480, 520);
  CHECK(large > 0.0);
  CHECK(large < 1.0);
  CHECK(large == Approx(0.21744829320410943).epsilon(1e-10));
  CHECK(mcnemar_exact_p(4900, 5100) == Approx(0.046585527704947389).epsilon(1e-10));
  CHECK(mcnemar_exact_p(5000, 5000) == 1.0);
  CHECK(mcnemar_exact_p(0, 1000) == Approx(1.8665272370064378e-301).epsilon(1e-9));
  CHECK(mcnemar_exact_p(0, 10000) == 0.0);  // 2^-9999: below the smallest double

  CHECK_THROWS_AS(mcnemar_exact_p(-1, 3), std::invalid_argument);
  CHECK_THROWS_AS(mcnemar_exact_p(3, -1), std::invalid_argument);
}
