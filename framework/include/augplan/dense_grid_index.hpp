// augplan SDK — a dense array index over the bounding box of sparse integer cells (map blocks,
// distance-field chunks): a lookup is an array read instead of a hash lookup.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace augplan {

/// Maps integer cells (x, y, z) of a box to `const T*` (nullptr = none). Does not own what it
/// points to. reset() refuses a box that would waste memory: over kMaxCells cells, or over 64
/// cells per occupied cell beyond 2^16 (a map whose blocks lie far apart keeps its hash).
template <class T>
class DenseGridIndex {
 public:
  static constexpr long long kMaxCells = 1 << 20;

  /// Empties the index and prepares it for the box [lo, hi] (inclusive) that holds `occupied`
  /// cells; false (and left empty) when the box is too large for that.
  bool reset(const std::array<int, 3>& lo, const std::array<int, 3>& hi, std::size_t occupied) {
    cells_.clear();
    const long long cap = std::min<long long>(kMaxCells, std::max<long long>(1 << 16, 64LL * occupied));
    long long total = 1;
    for (int a = 0; a < 3; ++a) {
      const long long n = 1LL + hi[a] - lo[a];  // in 64 bits: no overflow for any int box
      if (n < 1 || n > cap) return false;
      total *= n;  // <= cap^2 before the check below: no overflow either
      if (total > cap) return false;
      n_[a] = static_cast<int>(n);
    }
    lo_ = lo;
    cells_.assign(static_cast<std::size_t>(total), nullptr);
    return true;
  }
  bool empty() const { return cells_.empty(); }
  /// The cell must lie in the box given to reset().
  void set(int x, int y, int z, const T* p) { cells_[offset(x - lo_[0], y - lo_[1], z - lo_[2])] = p; }
  /// nullptr outside the box or where nothing was set.
  const T* find(int x, int y, int z) const {
    const long long u = static_cast<long long>(x) - lo_[0], v = static_cast<long long>(y) - lo_[1],
                    w = static_cast<long long>(z) - lo_[2];
    if (u < 0 || v < 0 || w < 0 || u >= n_[0] || v >= n_[1] || w >= n_[2]) return nullptr;
    return cells_[offset(u, v, w)];
  }

 private:
  std::size_t offset(long long u, long long v, long long w) const {
    return (static_cast<std::size_t>(w) * n_[1] + static_cast<std::size_t>(v)) * n_[0] + static_cast<std::size_t>(u);
  }
  std::array<int, 3> lo_{0, 0, 0}, n_{0, 0, 0};
  std::vector<const T*> cells_;
};

}  // namespace augplan
