#include "vfbeam/solvers/beam/banded_ldlt.hpp"

#include <algorithm>
#include <cmath>

namespace vfbeam {

void BandedLdlt::assign(const Eigen::SparseMatrix<double>& A) {
  n_ = static_cast<int>(A.rows());
  p_ = 0;
  for (int j = 0; j < A.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it)
      if (it.row() > it.col()) p_ = std::max(p_, static_cast<int>(it.row() - it.col()));
  band_.assign(static_cast<std::size_t>(n_) * (p_ + 1), 0.0);
  for (int j = 0; j < A.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it)
      if (it.row() >= it.col()) at(static_cast<int>(it.row()), static_cast<int>(it.col())) = it.value();
}

bool BandedLdlt::factorize() {
  // Column-oriented LDLᵀ: after step j, column j below the diagonal holds L(:, j) and the
  // diagonal holds D(j).
  for (int j = 0; j < n_; ++j) {
    const double d = at(j, j);
    if (!(std::abs(d) > 0.0) || !std::isfinite(d)) return false;
    const int iend = std::min(n_ - 1, j + p_);
    for (int i = j + 1; i <= iend; ++i) at(i, j) /= d;
    for (int k = j + 1; k <= iend; ++k) {
      const double lkd = at(k, j) * d;
      for (int i = k; i <= iend; ++i) at(i, k) -= at(i, j) * lkd;
    }
  }
  return true;
}

void BandedLdlt::solve_in_place(Eigen::VectorXd& b) const {
  for (int j = 0; j < n_; ++j) {
    const int iend = std::min(n_ - 1, j + p_);
    for (int i = j + 1; i <= iend; ++i) b[i] -= at(i, j) * b[j];
  }
  for (int j = 0; j < n_; ++j) b[j] /= at(j, j);
  for (int j = n_ - 1; j >= 0; --j) {
    const int iend = std::min(n_ - 1, j + p_);
    double s = b[j];
    for (int i = j + 1; i <= iend; ++i) s -= at(i, j) * b[i];
    b[j] = s;
  }
}

}  // namespace vfbeam
