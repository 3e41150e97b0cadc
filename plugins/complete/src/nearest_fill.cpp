#include "augplan/complete/nearest_fill.hpp"

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace augplan::complete {

NearestFillResult nearest_fill(const Image<float>& sparse, bool with_distance) {
  const int w = sparse.width(), h = sparse.height();
  NearestFillResult r;
  r.depth = Image<float>(w, h);
  if (with_distance) r.distance = Image<float>(w, h, 1, std::numeric_limits<float>::infinity());
  if (w == 0 || h == 0) return r;

  // Pass 1, per column: nearest valid row (-1 = none in this column). Swept row by row over all
  // columns at once, so that memory is read in order (a column walk strides a whole row), and
  // without branches, so that the compiler vectorises it (the per-file cost model in
  // CMakeLists.txt; on random 27 % valid pixels 0.65 -> 0.06 ms at 320x240).
  const std::size_t n = static_cast<std::size_t>(w) * h;
  std::vector<std::uint8_t> valid(n);
  std::vector<int> near_row(n);
  std::vector<int> last(w, -1);
  for (int y = 0; y < h; ++y) {
    const float* z = sparse.data() + static_cast<std::size_t>(y) * w;
    std::uint8_t* __restrict ok = valid.data() + static_cast<std::size_t>(y) * w;
    int* __restrict nr = near_row.data() + static_cast<std::size_t>(y) * w;
    int* __restrict above = last.data();
    for (int x = 0; x < w; ++x) {
      const bool v = (z[x] > 0.0f) & (z[x] < std::numeric_limits<float>::infinity());  // NaN: false
      ok[x] = v;
      above[x] = v ? y : above[x];
      nr[x] = above[x];
    }
  }
  for (const std::uint8_t v : valid) r.valid += v;
  std::vector<char> column_has(w, 0);
  for (int x = 0; x < w; ++x) column_has[x] = last[x] >= 0;
  std::fill(last.begin(), last.end(), -1);
  for (int y = h - 1; y >= 0; --y) {
    const std::uint8_t* ok = valid.data() + static_cast<std::size_t>(y) * w;
    int* __restrict nr = near_row.data() + static_cast<std::size_t>(y) * w;
    int* __restrict below = last.data();
    for (int x = 0; x < w; ++x) {
      const int b = ok[x] ? y : below[x], a = nr[x];
      below[x] = b;
      nr[x] = ((b >= 0) & ((a < 0) | (b - y < y - a))) ? b : a;  // a tie keeps the row above
    }
  }
  if (r.valid == 0) return r;

  // Pass 2, per row: x* = argmin_x' (x - x')^2 + g(x')^2 over columns with a valid pixel
  // (every column with one has a finite g in every row). The lower envelope of the parabolas
  // (Felzenszwalb & Huttenlocher 2012) with its boundaries kept as exact fractions num / den
  // (den > 0): integer cross-multiplication instead of a division per comparison. Up to 2048 x
  // 2048 pixels two different boundaries lie further apart (>= 1 / (2 w)^2) than the rounding of
  // their quotients in double, so this decides every comparison, ties included, as those did.
  std::vector<int> v(w);                       // parabola apexes of the lower envelope
  std::vector<std::int64_t> zn(w + 1), zd(w + 1);  // boundary k between v[k-1] and v[k]: zn / zd
  std::vector<std::int64_t> g(w);              // f(q) + q^2 of the row's columns with a valid pixel
  for (int y = 0; y < h; ++y) {
    const int* nr = &near_row[static_cast<std::size_t>(y) * w];
    for (int q = 0; q < w; ++q) {
      if (!column_has[q]) continue;
      const std::int64_t d = nr[q] - y;
      g[q] = d * d + static_cast<std::int64_t>(q) * q;
    }
    // Boundary 0 is -infinity, the one after the top is +infinity (kept implicit).
    int k = -1;
    for (int q = 0; q < w; ++q) {
      if (!column_has[q]) continue;
      const std::int64_t fq = g[q];
      // Pop while the intersection with the top, (fq - g[p]) / (2 (q - p)), is <= its boundary.
      while (k > 0) {
        const int p = v[k];
        if ((fq - g[p]) * zd[k] <= zn[k] * (2 * static_cast<std::int64_t>(q - p))) --k;
        else break;
      }
      ++k;
      v[k] = q;
      if (k > 0) zn[k] = fq - g[v[k - 1]], zd[k] = 2 * static_cast<std::int64_t>(q - v[k - 1]);
    }
    const int top = k;
    int j = 0;
    for (int x = 0; x < w; ++x) {
      while (j < top && zn[j + 1] < static_cast<std::int64_t>(x) * zd[j + 1]) ++j;
      const int sx = v[j], sy = nr[sx];
      r.depth.at(x, y) = sparse.at(sx, sy);
      if (with_distance) {
        const double dx = x - sx, dy = y - sy;
        r.distance.at(x, y) = static_cast<float>(std::sqrt(dx * dx + dy * dy));
      }
    }
  }
  return r;
}

}  // namespace augplan::complete
