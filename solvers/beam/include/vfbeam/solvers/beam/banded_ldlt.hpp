#pragma once
/// \file banded_ldlt.hpp
/// A small dense-band LDLᵀ for symmetric banded matrices (no pivoting). It is the floor the
/// benchmarks compare the sparse path against, and an independent cross-check in tests.
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace vfbeam {

class BandedLdlt {
public:
  /// Copy the lower band of A (half-bandwidth detected from the pattern).
  void assign(const Eigen::SparseMatrix<double>& A);
  /// In-place LDLᵀ. False on a zero or non-finite pivot.
  bool factorize();
  /// Solve in place.
  void solve_in_place(Eigen::VectorXd& b) const;
  int bandwidth() const { return p_; }

private:
  int n_ = 0, p_ = 0;
  std::vector<double> band_;  // band_[j*(p+1) + (i-j)] = A(i, j), i ≥ j
  double& at(int i, int j) { return band_[static_cast<std::size_t>(j) * (p_ + 1) + (i - j)]; }
  double at(int i, int j) const { return band_[static_cast<std::size_t>(j) * (p_ + 1) + (i - j)]; }
};

}  // namespace vfbeam
