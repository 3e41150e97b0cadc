#include "banded_cholesky.hpp"

#include <algorithm>
#include <cmath>

namespace augplan::trajectory::detail {

bool banded_cholesky_solve(Band& M, Rhs& B) {
  const int n = M.n, w = M.w, stride = w + 1;
  double* L = M.data.data();
  auto row = [&](int i) { return L + static_cast<std::size_t>(i) * stride + w - i; };  // row(i)[c] = M(i, c)
  // Jacobi scaling: M' = D M D with D = diag(1 / sqrt(M_ii)); solve M' Y = D B, X = D Y.
  Eigen::VectorXd D(n);
  for (int i = 0; i < n; ++i) {
    const double dii = row(i)[i];
    if (!(dii > 0.0)) return false;
    D[i] = 1.0 / std::sqrt(dii);
  }
  for (int i = 0; i < n; ++i) {
    double* r = row(i);
    for (int c = std::max(0, i - w); c <= i; ++c) r[c] *= D[i] * D[c];
  }
  // M' = L L^T in place, row by row (left-looking): L(i, j) = (M(i, j) - L(i, :j) . L(j, :j)) / L(j, j).
  for (int i = 0; i < n; ++i) {
    double* ri = row(i);
    const int lo = std::max(0, i - w);
    for (int j = lo; j <= i; ++j) {
      const double* rj = row(j);
      double s = ri[j];
      for (int c = lo; c < j; ++c) s -= ri[c] * rj[c];
      if (j < i) {
        ri[j] = s / rj[j];
      } else {
        if (!(s > 1e-14)) return false;
        ri[i] = std::sqrt(s);
      }
    }
  }
  for (int i = 0; i < n; ++i) B.row(i) *= D[i];
  for (int i = 0; i < n; ++i) {  // L y = b
    const double* ri = row(i);
    for (int c = std::max(0, i - w); c < i; ++c) B.row(i) -= ri[c] * B.row(c);
    B.row(i) /= ri[i];
  }
  for (int i = n - 1; i >= 0; --i) {  // L^T x = y
    for (int k = i + 1; k <= std::min(n - 1, i + w); ++k) B.row(i) -= row(k)[i] * B.row(k);
    B.row(i) /= row(i)[i];
  }
  for (int i = 0; i < n; ++i) B.row(i) *= D[i];
  return true;
}

}  // namespace augplan::trajectory::detail
