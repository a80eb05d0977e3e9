#include "vfbeam/solvers/beam/sparse_ldlt.hpp"

#include <algorithm>
#include <stdexcept>

#include <Eigen/CholmodSupport>

#include "vfbeam/core/errors.hpp"

namespace vfbeam {
namespace {

/// Eigen's CHOLMOD wrapper, with a solve into preallocated workspaces (cholmod_solve2) instead
/// of a fresh allocation per solve.
class Cholmod : public Eigen::CholmodSimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper> {
public:
  using Base = Eigen::CholmodSimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper>;
  ~Cholmod() {
    cholmod_free_dense(&X_, &this->cholmod());
    cholmod_free_dense(&Y_, &this->cholmod());
    cholmod_free_dense(&E_, &this->cholmod());
  }
  /// X = A⁻¹ B for the columns of the column-major rows × cols array b.
  bool solve_into(const double* b, Eigen::Index rows, Eigen::Index cols, double* x) {
    cholmod_dense B;
    B.nrow = B.d = static_cast<std::size_t>(rows);
    B.ncol = static_cast<std::size_t>(cols);
    B.nzmax = B.nrow * B.ncol;
    B.x = const_cast<double*>(b);
    B.z = nullptr;
    B.xtype = CHOLMOD_REAL;
    B.dtype = CHOLMOD_DOUBLE;
    if (!cholmod_solve2(CHOLMOD_A, this->m_cholmodFactor, &B, nullptr, &X_, nullptr, &Y_, &E_, &this->cholmod()))
      return false;
    std::copy_n(static_cast<const double*>(X_->x), rows * cols, x);
    return true;
  }

private:
  cholmod_dense *X_ = nullptr, *Y_ = nullptr, *E_ = nullptr;
};

}  // namespace

struct SparseLdlt::Impl {
  Impl() {
    // The beam matrices are banded in their natural order: no fill-reducing permutation; the
    // upper triangle is what the simplicial factorisation reads, so no transpose per refactor.
    cholmod_common& c = solver.cholmod();
    c.nmethods = 1;
    c.method[0].ordering = CHOLMOD_NATURAL;
    c.postorder = 0;
  }
  Cholmod solver;
  bool analyzed = false;
  bool factored = false;
};

SparseLdlt::SparseLdlt() : impl_(std::make_unique<Impl>()) {}
SparseLdlt::~SparseLdlt() = default;
SparseLdlt::SparseLdlt(SparseLdlt&&) noexcept = default;
SparseLdlt& SparseLdlt::operator=(SparseLdlt&&) noexcept = default;

void SparseLdlt::analyze(const Eigen::SparseMatrix<double>& A) {
  impl_->solver.analyzePattern(A);
  impl_->analyzed = impl_->solver.info() == Eigen::Success;
  impl_->factored = false;
  if (!impl_->analyzed) throw SolverFailure("CHOLMOD symbolic analysis failed");
}

bool SparseLdlt::factorize(const Eigen::SparseMatrix<double>& A) {
  if (!impl_->analyzed) analyze(A);
  impl_->solver.factorize(A);
  impl_->factored = impl_->solver.info() == Eigen::Success;
  return impl_->factored;
}

Eigen::VectorXd SparseLdlt::solve(const Eigen::VectorXd& b) const {
  Eigen::VectorXd x;
  solve(b, x);
  return x;
}

void SparseLdlt::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  if (!impl_->factored) throw InternalError("SparseLdlt::solve before a successful factorize");
  x.resize(b.size());
  if (!impl_->solver.solve_into(b.data(), b.size(), 1, x.data())) x.setConstant(NAN);
}

void SparseLdlt::solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const {
  if (!impl_->factored) throw InternalError("SparseLdlt::solve before a successful factorize");
  X.resize(B.rows(), B.cols());
  if (!impl_->solver.solve_into(B.data(), B.rows(), B.cols(), X.data())) X.setConstant(NAN);
}

bool SparseLdlt::analyzed() const { return impl_->analyzed; }

}  // namespace vfbeam
