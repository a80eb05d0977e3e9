#pragma once
/// \file sparse_ldlt.hpp
/// Sparse symmetric LDLᵀ factorisation through CHOLMOD (simplicial), behind a small
/// interface: analyse the pattern once, refactorise numerically many times, solve.
/// The CHOLMOD headers stay in the .cpp file.
#include <memory>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace vfbeam {

class SparseLdlt {
public:
  SparseLdlt();
  ~SparseLdlt();
  SparseLdlt(SparseLdlt&&) noexcept;
  SparseLdlt& operator=(SparseLdlt&&) noexcept;

  /// Symbolic analysis (fill-reducing ordering, elimination tree) of the lower triangle of A.
  void analyze(const Eigen::SparseMatrix<double>& A);
  /// Numeric factorisation of A (same pattern as analysed). False when CHOLMOD fails or the
  /// matrix is numerically singular.
  bool factorize(const Eigen::SparseMatrix<double>& A);
  /// x = A⁻¹ b with the last successful factorisation (cholmod_solve2 into workspaces kept
  /// between calls).
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  /// The same into x (no allocation once x has the size of b).
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
  /// X = A⁻¹ B for several right sides in one pass over the factor.
  void solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const;
  bool analyzed() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vfbeam
