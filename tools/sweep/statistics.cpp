#include "statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace augplan::sweep {

Interval wilson_interval(int successes, int n, double z) {
  if (n < 0 || successes < 0 || successes > n)
    throw std::invalid_argument("wilson_interval: need 0 <= successes <= n, got " + std::to_string(successes) +
                                " of " + std::to_string(n));
  if (!std::isfinite(z) || z < 0) throw std::invalid_argument("wilson_interval: z must be finite and >= 0");
  if (n == 0) return {0.0, 1.0};
  const double nn = n, p = successes / nn, z2 = z * z;
  const double denom = 1.0 + z2 / nn;
  const double centre = (p + z2 / (2.0 * nn)) / denom;
  const double half = z / denom * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  // At 0 (n) successes the bound equals 0 (1) exactly in exact arithmetic; rounding must not
  // move it off.
  const double lo = successes == 0 ? 0.0 : std::clamp(centre - half, 0.0, 1.0);
  const double hi = successes == n ? 1.0 : std::clamp(centre + half, 0.0, 1.0);
  return {lo, hi};
}

double mcnemar_exact_p(int b, int c) {
  if (b < 0 || c < 0)
    throw std::invalid_argument("mcnemar_exact_p: discordant counts must be >= 0, got b = " + std::to_string(b) +
                                ", c = " + std::to_string(c));
  const long long m = static_cast<long long>(b) + c;
  if (m == 0) return 1.0;
  const long long k = std::min(b, c);
  // P(X = i) for X ~ Binomial(m, 1/2) increases with i up to m/2 and k <= m/2: start at the
  // largest term i = k (log space, so 2^-m cannot underflow on its own) and walk down with
  // P(X = i - 1) = P(X = i) · i / (m - i + 1), which keeps every term's relative error small.
  const double md = static_cast<double>(m);
  const double log_term = std::lgamma(md + 1) - std::lgamma(static_cast<double>(k) + 1) -
                          std::lgamma(static_cast<double>(m - k) + 1) - md * std::log(2.0);
  double term = std::exp(log_term), tail = 0;
  for (long long i = k; i >= 0 && term > 0; --i) {
    tail += term;
    if (term < tail * 1e-17) break;  // the rest cannot change the sum
    term *= static_cast<double>(i) / static_cast<double>(m - i + 1);
  }
  return std::min(1.0, 2.0 * tail);
}

}  // namespace augplan::sweep
