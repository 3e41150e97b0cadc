// The k-th largest of a float array in linear time (the threshold of the gradient sparsifier).
#pragma once

#include <cstddef>

namespace augplan::sparsify {

/// The k-th largest of v[0..n), no NaN among them: the value std::nth_element with std::greater
/// leaves at position k - 1 (equal values count as often as they occur; of -0 and +0, which
/// compare equal, either may be returned). A two-digit radix selection over the values'
/// order-preserving bit patterns: two passes over v, about a third of nth_element's time on a
/// 320x240 image. Throws std::invalid_argument unless 1 <= k <= n.
float kth_largest(const float* v, std::size_t n, std::size_t k);

}  // namespace augplan::sparsify
