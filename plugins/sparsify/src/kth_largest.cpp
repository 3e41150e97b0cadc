#include "augplan/sparsify/kth_largest.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace augplan::sparsify {
namespace {

/// Order-preserving key of a float that is not NaN (IEEE 754 bits, negatives flipped).
std::uint32_t order_key(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return (b & 0x80000000u) ? ~b : (b | 0x80000000u);
}

}  // namespace

float kth_largest(const float* v, std::size_t n, std::size_t k) {
  if (k == 0 || k > n)
    throw std::invalid_argument("kth_largest: k = " + std::to_string(k) + ", expected 1 <= k <= n = " + std::to_string(n));
  std::vector<std::uint32_t> count(1u << 16, 0);
  for (std::size_t i = 0; i < n; ++i) ++count[order_key(v[i]) >> 16];
  std::uint32_t hi = 0xFFFFu;
  for (;; --hi) {  // the high digit of the answer: the bin where the count from the top reaches k
    if (count[hi] >= k) break;
    k -= count[hi];
  }
  std::vector<std::uint32_t> low;
  for (std::size_t i = 0; i < n; ++i)
    if (const std::uint32_t key = order_key(v[i]); key >> 16 == hi) low.push_back(key);
  std::fill(count.begin(), count.end(), 0u);
  for (std::uint32_t key : low) ++count[key & 0xFFFFu];
  std::uint32_t lo = 0xFFFFu;
  for (;; --lo) {
    if (count[lo] >= k) break;
    k -= count[lo];
  }
  const std::uint32_t key = (hi << 16) | lo;
  const std::uint32_t b = (key & 0x80000000u) ? (key & 0x7FFFFFFFu) : ~key;
  float f;
  std::memcpy(&f, &b, sizeof f);
  return f;
}

}  // namespace augplan::sparsify
