#include "vfbeam/solvers/sparse_ldlt.hpp"

#include <stdexcept>

#include <Eigen/CholmodSupport>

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
  /// After a factorisation: can solve_factor() use the factor's arrays directly? (A
  /// simplicial, numeric LDLᵀ with the diagonal first in every column.)
  bool check_layout() {
    const cholmod_factor* L = this->m_cholmodFactor;
    direct_ = false;
    if (!L || L->is_super || L->is_ll || L->xtype != CHOLMOD_REAL || L->itype != CHOLMOD_INT || !L->Perm) return false;
    const int* Lp = static_cast<const int*>(L->p);
    const int* Li = static_cast<const int*>(L->i);
    const int* Lnz = static_cast<const int*>(L->nz);
    for (std::size_t j = 0; j < L->n; ++j)
      if (Lnz[j] < 1 || Li[Lp[j]] != static_cast<int>(j)) return false;
    direct_ = true;
    return true;
  }
  /// x = A⁻¹ b = Pᵀ L⁻ᵀ D⁻¹ L⁻¹ P b with the factor's own arrays: two sparse triangular sweeps,
  /// without the per-call set-up of cholmod_solve2 (which dominates for small banded systems).
  bool solve_factor(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
    if (!direct_) return solve_into(b, x);
    const cholmod_factor* L = this->m_cholmodFactor;
    const int n = static_cast<int>(L->n);
    const int* Lp = static_cast<const int*>(L->p);
    const int* Li = static_cast<const int*>(L->i);
    const int* Lnz = static_cast<const int*>(L->nz);
    const int* P = static_cast<const int*>(L->Perm);
    const double* Lx = static_cast<const double*>(L->x);
    y_.resize(n);
    for (int k = 0; k < n; ++k) y_[k] = b[P[k]];
    for (int j = 0; j < n; ++j) {  // L y = P b (unit diagonal)
      const double yj = y_[j];
      for (int p = Lp[j] + 1; p < Lp[j] + Lnz[j]; ++p) y_[Li[p]] -= Lx[p] * yj;
    }
    for (int j = 0; j < n; ++j) y_[j] /= Lx[Lp[j]];  // D
    for (int j = n - 1; j >= 0; --j) {  // Lᵀ z = y
      double yj = y_[j];
      for (int p = Lp[j] + 1; p < Lp[j] + Lnz[j]; ++p) yj -= Lx[p] * y_[Li[p]];
      y_[j] = yj;
    }
    x.resize(n);
    for (int k = 0; k < n; ++k) x[P[k]] = y_[k];
    return true;
  }
  bool solve_into(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
    cholmod_dense B;
    B.nrow = B.d = static_cast<std::size_t>(b.size());
    B.ncol = 1;
    B.nzmax = B.nrow;
    B.x = const_cast<double*>(b.data());
    B.z = nullptr;
    B.xtype = CHOLMOD_REAL;
    B.dtype = CHOLMOD_DOUBLE;
    if (!cholmod_solve2(CHOLMOD_A, this->m_cholmodFactor, &B, nullptr, &X_, nullptr, &Y_, &E_, &this->cholmod()))
      return false;
    x = Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(X_->x), b.size());
    return true;
  }

private:
  cholmod_dense *X_ = nullptr, *Y_ = nullptr, *E_ = nullptr;
  Eigen::VectorXd y_;
  bool direct_ = false;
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
  if (!impl_->analyzed) throw std::runtime_error("CHOLMOD symbolic analysis failed");
}

bool SparseLdlt::factorize(const Eigen::SparseMatrix<double>& A) {
  if (!impl_->analyzed) analyze(A);
  impl_->solver.factorize(A);
  impl_->factored = impl_->solver.info() == Eigen::Success;
  if (impl_->factored) impl_->solver.check_layout();
  return impl_->factored;
}

Eigen::VectorXd SparseLdlt::solve(const Eigen::VectorXd& b) const {
  Eigen::VectorXd x;
  solve(b, x);
  return x;
}

void SparseLdlt::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  if (!impl_->factored) throw std::logic_error("SparseLdlt::solve before a successful factorize");
  if (!impl_->solver.solve_factor(b, x)) x = Eigen::VectorXd::Constant(b.size(), NAN);
}

Eigen::VectorXd SparseLdlt::solve_with_cholmod(const Eigen::VectorXd& b) const {
  if (!impl_->factored) throw std::logic_error("SparseLdlt::solve before a successful factorize");
  Eigen::VectorXd x;
  if (!impl_->solver.solve_into(b, x)) x = Eigen::VectorXd::Constant(b.size(), NAN);
  return x;
}

bool SparseLdlt::analyzed() const { return impl_->analyzed; }

}  // namespace vfbeam
