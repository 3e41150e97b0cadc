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
  auto valid = [&](int x, int y) {
    const float z = sparse.at(x, y);
    return z > 0.0f && std::isfinite(z);
  };

  // Pass 1, per column: nearest valid row (-1 = none in this column). Swept row by row over all
  // columns at once, so that memory is read in order (a column walk strides a whole row).
  std::vector<int> near_row(static_cast<std::size_t>(w) * h, -1);
  std::vector<int> last(w, -1);
  for (int y = 0; y < h; ++y) {
    int* nr = &near_row[static_cast<std::size_t>(y) * w];
    for (int x = 0; x < w; ++x) {
      if (valid(x, y)) {
        last[x] = y;
        ++r.valid;
      }
      nr[x] = last[x];
    }
  }
  std::vector<char> column_has(w, 0);
  for (int x = 0; x < w; ++x) column_has[x] = last[x] >= 0;
  std::fill(last.begin(), last.end(), -1);
  for (int y = h - 1; y >= 0; --y) {
    int* nr = &near_row[static_cast<std::size_t>(y) * w];
    for (int x = 0; x < w; ++x) {
      if (valid(x, y)) last[x] = y;
      if (last[x] >= 0 && (nr[x] < 0 || last[x] - y < y - nr[x])) nr[x] = last[x];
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
