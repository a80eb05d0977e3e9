#include "vfbeam/solvers/sparse_ldlt.hpp"

#include <stdexcept>

#include <Eigen/CholmodSupport>

namespace vfbeam {

struct SparseLdlt::Impl {
  Impl() {
    // The beam matrices are banded in their natural order: no fill-reducing permutation
    // (which would also cost a permuted transpose at every refactorisation).
    cholmod_common& c = solver.cholmod();
    c.nmethods = 1;
    c.method[0].ordering = CHOLMOD_NATURAL;
    c.postorder = 0;
  }
  Eigen::CholmodSimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper> solver;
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
  if (!impl_->analyzed) throw std::runtime_error("CHOLMOD symbolic analysis failed");
}

bool SparseLdlt::factorize(const Eigen::SparseMatrix<double>& A) {
  if (!impl_->analyzed) analyze(A);
  impl_->solver.factorize(A);
  impl_->factored = impl_->solver.info() == Eigen::Success;
  return impl_->factored;
}

Eigen::VectorXd SparseLdlt::solve(const Eigen::VectorXd& b) const {
  if (!impl_->factored) throw std::logic_error("SparseLdlt::solve before a successful factorize");
  return impl_->solver.solve(b);
}

bool SparseLdlt::analyzed() const { return impl_->analyzed; }

}  // namespace vfbeam
