#include "vfbeam/continuation/level_set.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace vfbeam::continuation {

Eigen::VectorXd LevelSetProblem::pack(const Eigen::VectorXd& x, double mu1) const {
  Eigen::VectorXd X(x.size() + 1);
  X << x, mu1;
  return X;
}

void LevelSetProblem::residual(const Eigen::VectorXd& X, double lambda, Eigen::VectorXd& R) {
  const int n = p_.size();
  x_ = X.head(n);
  const double m1 = X[n];
  Eigen::VectorXd F;
  p_.residual(x_, m1, lambda, F);
  R.resize(n + 1);
  R.head(n) = F;
  R[n] = p_.indicator(x_, m1, lambda);
}

double LevelSetProblem::residual_norm(const Eigen::VectorXd& X, double lambda, const Eigen::VectorXd& R) {
  const int n = p_.size();
  const double g = std::abs(R[n]) / p_.indicator_scale();
  const double f = p_.residual_norm(X.head(n), X[n], lambda, R.head(n));
  return std::isfinite(f) && std::isfinite(g) ? std::max(f, g) : std::numeric_limits<double>::quiet_NaN();
}

bool LevelSetProblem::accept(const Eigen::VectorXd& X, double lambda, const Eigen::VectorXd& R, double tol,
                             const Eigen::VectorXd& dX) {
  const int n = p_.size();
  return p_.accept(X.head(n), X[n], lambda, R.head(n), tol, dX.size() == 0 ? Eigen::VectorXd() : Eigen::VectorXd(dX.head(n)));
}

bool LevelSetProblem::linearize(const Eigen::VectorXd& X, double lambda) {
  const int n = p_.size();
  x_ = X.head(n);
  const bool ok = p_.linearize(x_, X[n], lambda);
  p_.parameter_derivatives(Fm1_, Fm2_);
  p_.indicator_gradient(gx_, gm1_, gm2_);
  if (!ok) return false;
  // Bordering: z = F_x⁻¹ F_μ1, Schur complement s = g_μ1 − g_xᵀ z.
  p_.solve(Fm1_, z_);
  schur_ = gm1_ - gx_.dot(z_);
  const double scale = std::abs(gm1_) + (gx_.cwiseAbs().array() * z_.cwiseAbs().array()).sum();
  return std::isfinite(schur_) && std::abs(schur_) > 1e-12 * scale;
}

void LevelSetProblem::parameter_derivative(Eigen::VectorXd& R_lambda) {
  const int n = p_.size();
  R_lambda.resize(n + 1);
  R_lambda.head(n) = Fm2_;
  R_lambda[n] = gm2_;
}

void LevelSetProblem::solve(const Eigen::VectorXd& b, Eigen::VectorXd& y) {
  // [F_x F_μ1; g_xᵀ g_μ1] [y_x; y_μ] = [b_x; b_g]: y_μ = (b_g − g_xᵀ F_x⁻¹ b_x)/s,
  // y_x = F_x⁻¹ b_x − z y_μ.
  const int n = p_.size();
  p_.solve(b.head(n), y1_);
  const double ym = (b[n] - gx_.dot(y1_)) / schur_;
  y.resize(n + 1);
  y.head(n) = y1_ - z_ * ym;
  y[n] = ym;
}

bool LevelSetProblem::jacobian(Eigen::SparseMatrix<double>& J) {
  Eigen::SparseMatrix<double> Fx;
  if (!p_.jacobian(Fx)) return false;
  const int n = p_.size();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(Fx.nonZeros()) + 2 * static_cast<std::size_t>(n) + 1);
  for (int k = 0; k < Fx.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(Fx, k); it; ++it) t.emplace_back(it.row(), it.col(), it.value());
  for (int i = 0; i < n; ++i) {
    if (Fm1_[i] != 0.0) t.emplace_back(i, n, Fm1_[i]);
    if (gx_[i] != 0.0) t.emplace_back(n, i, gx_[i]);
  }
  t.emplace_back(n, n, gm1_);
  J.resize(n + 1, n + 1);
  J.setFromTriplets(t.begin(), t.end());
  return true;
}

Eigen::VectorXd LevelSetProblem::weights() const {
  Eigen::VectorXd w(size());
  w.head(p_.size()) = p_.weights();
  w[p_.size()] = 1.0;
  return w;
}

}  // namespace vfbeam::continuation
