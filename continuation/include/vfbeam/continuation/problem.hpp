#pragma once
/// \file problem.hpp
/// What the continuation engine needs from a problem F(x, λ) = 0, x ∈ ℝⁿ, λ ∈ ℝ. The engine
/// knows nothing else about it.
#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace vfbeam::continuation {

class Problem {
public:
  virtual ~Problem() = default;

  /// Number of unknowns n.
  virtual int size() const = 0;
  /// F(x, λ).
  virtual void residual(const Eigen::VectorXd& x, double lambda, Eigen::VectorXd& F) = 0;
  /// Dimensionless size of the residual F = F(x, λ) for the convergence test (e.g. a scaled,
  /// relative norm): a function of its arguments alone, whatever was evaluated before.
  virtual double residual_norm(const Eigen::VectorXd& x, double lambda, const Eigen::VectorXd& F) {
    (void)x;
    (void)lambda;
    return F.norm();
  }
  /// Whether the corrector may stop at the iterate x, whose residual F = F(x, λ) has a norm
  /// within tol; dx is the correction that led to x (empty at a predicted point). True by
  /// default. A problem whose residual_norm discounts round-off it cannot resolve (a floor
  /// above tol) accepts such an iterate only when the correction shows convergence, as a
  /// Newton solver's precision-limited stop does.
  virtual bool accept(const Eigen::VectorXd& x, double lambda, const Eigen::VectorXd& F, double tol,
                      const Eigen::VectorXd& dx) {
    (void)x;
    (void)lambda;
    (void)F;
    (void)tol;
    (void)dx;
    return true;
  }
  /// Assemble and factorise F_x at (x, λ); false when F_x is singular or cannot be factorised
  /// (jacobian() and parameter_derivative() must still work after a false return).
  virtual bool linearize(const Eigen::VectorXd& x, double lambda) = 0;
  /// F_λ at the linearisation point.
  virtual void parameter_derivative(Eigen::VectorXd& F_lambda) = 0;
  /// y = F_x⁻¹ b with the last successful linearisation.
  virtual void solve(const Eigen::VectorXd& b, Eigen::VectorXd& y) = 0;
  /// Y = F_x⁻¹ B for several right sides at once (a factorisation usually solves two for
  /// little more than the price of one); column by column by default.
  virtual void solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& Y) {
    Y.resize(B.rows(), B.cols());
    Eigen::VectorXd y;
    for (Eigen::Index j = 0; j < B.cols(); ++j) {
      solve(Eigen::VectorXd(B.col(j)), y);
      Y.col(j) = y;
    }
  }
  /// The sparse Jacobian F_x at the linearisation point (used by the fallback solve of the
  /// bordered system). Return false when not available.
  virtual bool jacobian(Eigen::SparseMatrix<double>& F_x) { (void)F_x; return false; }
  /// Positive weights w of the arclength norm ‖(x, λ)‖² = Σ (w_i x_i)² + λ²; ones by default.
  virtual Eigen::VectorXd weights() const { return Eigen::VectorXd::Ones(size()); }
};

}  // namespace vfbeam::continuation
