// Internal: Cholesky factorisation of a symmetric positive definite band matrix.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace augplan::trajectory::detail {

/// Lower band of an n x n matrix M with half bandwidth w, row-major: row i holds columns
/// i - w .. i contiguously, M(i, c) at i * (w + 1) + (c - i + w) (entries left of column 0 unused).
struct Band {
  int n = 0, w = 0;
  std::vector<double> data;
  Band(int n_, int w_) : n(n_), w(w_), data(static_cast<std::size_t>(n_) * (w_ + 1), 0.0) {}
  double& operator()(int i, int c) { return data[static_cast<std::size_t>(i) * (w + 1) + (c - i + w)]; }
};

using Rhs = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// Solves M X = B in place of B. Symmetric Jacobi scaling first, so that badly scaled but
/// well-posed systems factor accurately. Returns false when M is not positive definite.
bool banded_cholesky_solve(Band& M, Rhs& B);

}  // namespace augplan::trajectory::detail
