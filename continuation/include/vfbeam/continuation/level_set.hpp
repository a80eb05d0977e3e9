#pragma once
/// \file level_set.hpp
/// Level sets of an indicator traced as curves in a two-parameter plane. A problem
/// F(x; μ1, μ2) = 0 with a scalar indicator g(x; μ1, μ2) has, where g changes sign between
/// solutions, a curve {(μ1, μ2) : F = 0, g = 0}. LevelSetProblem turns it into the engine's
/// one-parameter problem: the state X = (x, μ1), the parameter λ = μ2, the residual
/// [F; g] (codimension-one continuation, as for fold curves). Turning points of the curve in
/// μ2 are the engine's folds, so the curve is followed through them. The augmented Jacobian
/// [[F_x, F_μ1], [g_xᵀ, g_μ1]] is solved by bordering with the problem's own factorisation of
/// F_x; where its Schur complement g_μ1 − g_xᵀ F_x⁻¹ F_μ1 vanishes (a turning point in μ2),
/// linearize() reports it and the engine falls back to the assembled matrix.
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "vfbeam/continuation/problem.hpp"

namespace vfbeam::continuation {

/// What LevelSetProblem needs: the problem, its two parameters and the indicator.
class TwoParameterProblem {
public:
  virtual ~TwoParameterProblem() = default;
  virtual int size() const = 0;
  /// F(x; μ1, μ2).
  virtual void residual(const Eigen::VectorXd& x, double mu1, double mu2, Eigen::VectorXd& F) = 0;
  /// Dimensionless size of F = F(x; μ1, μ2) for the convergence test (Problem::residual_norm).
  virtual double residual_norm(const Eigen::VectorXd& x, double mu1, double mu2, const Eigen::VectorXd& F) {
    (void)x;
    (void)mu1;
    (void)mu2;
    return F.norm();
  }
  /// Whether an iterate with its norm within tol may be accepted (Problem::accept).
  virtual bool accept(const Eigen::VectorXd& x, double mu1, double mu2, const Eigen::VectorXd& F, double tol,
                      const Eigen::VectorXd& dx) {
    (void)x;
    (void)mu1;
    (void)mu2;
    (void)F;
    (void)tol;
    (void)dx;
    return true;
  }
  /// g(x; μ1, μ2).
  virtual double indicator(const Eigen::VectorXd& x, double mu1, double mu2) = 0;
  /// The size of g that counts as 1 in the convergence test (its unit).
  virtual double indicator_scale() const { return 1.0; }
  /// Assemble and factorise F_x, and prepare F_μ1, F_μ2 and ∇g at (x; μ1, μ2); false when F_x
  /// cannot be factorised.
  virtual bool linearize(const Eigen::VectorXd& x, double mu1, double mu2) = 0;
  /// F_μ1 and F_μ2 at the linearisation point.
  virtual void parameter_derivatives(Eigen::VectorXd& F_mu1, Eigen::VectorXd& F_mu2) = 0;
  /// g_x, g_μ1, g_μ2 at the linearisation point.
  virtual void indicator_gradient(Eigen::VectorXd& g_x, double& g_mu1, double& g_mu2) = 0;
  /// y = F_x⁻¹ b with the last linearisation.
  virtual void solve(const Eigen::VectorXd& b, Eigen::VectorXd& y) = 0;
  /// The sparse F_x at the linearisation point; false when not available.
  virtual bool jacobian(Eigen::SparseMatrix<double>& F_x) { (void)F_x; return false; }
  /// Weights of the arclength norm for x (ones by default); μ1 and μ2 count with weight 1.
  virtual Eigen::VectorXd weights() const { return Eigen::VectorXd::Ones(size()); }
};

class LevelSetProblem : public Problem {
public:
  explicit LevelSetProblem(TwoParameterProblem& p) : p_(p) {}
  int size() const override { return p_.size() + 1; }
  void residual(const Eigen::VectorXd& X, double lambda, Eigen::VectorXd& R) override;
  /// max(the problem's norm of F, |g| / indicator_scale).
  double residual_norm(const Eigen::VectorXd& X, double lambda, const Eigen::VectorXd& R) override;
  /// The problem's accept on the x part (the indicator has no floor).
  bool accept(const Eigen::VectorXd& X, double lambda, const Eigen::VectorXd& R, double tol,
              const Eigen::VectorXd& dX) override;
  bool linearize(const Eigen::VectorXd& X, double lambda) override;
  void parameter_derivative(Eigen::VectorXd& R_lambda) override;
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& y) override;
  bool jacobian(Eigen::SparseMatrix<double>& J) override;
  Eigen::VectorXd weights() const override;

  /// The state X = (x, μ1) of a solution x at μ1.
  Eigen::VectorXd pack(const Eigen::VectorXd& x, double mu1) const;
  /// μ1 of a state.
  static double mu1(const Eigen::VectorXd& X) { return X[X.size() - 1]; }

private:
  TwoParameterProblem& p_;
  Eigen::VectorXd x_, Fm1_, Fm2_, gx_, z_, y1_;
  double gm1_ = 0, gm2_ = 0, schur_ = 0;
};

}  // namespace vfbeam::continuation
