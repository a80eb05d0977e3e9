#pragma once
/// \file plane_problem.hpp
/// The boundary tracing's problem (internal to vfbeam::maps): the coupled problem in a plane of
/// two activations with one pattern indicator as a two-parameter continuation problem, the
/// patterns on a level set's two sides, and Newton onto the level set with a second condition.
#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "vfbeam/continuation/level_set.hpp"
#include "vfbeam/core/glottal_pattern.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/pattern_indicators.hpp"
#include "vfbeam/solvers/coupled/coupled_problem.hpp"
#include "vfbeam/solvers/coupled/glottal_frame.hpp"
#include "vfbeam/solvers/maps/boundary_tracing.hpp"

namespace vfbeam::maps_detail {

/// The activation direction that moves every muscle of `muscles` by one.
Activations direction_of(const std::vector<Muscle>& muscles);

/// The coupled problem in the activation plane with one pattern indicator: the parameters
/// (μ1, μ2) are (a_x, a_y), or (a_y, a_x) when `swapped`.
class PlaneProblem : public continuation::TwoParameterProblem {
public:
  PlaneProblem(CoupledProblem& p, const BoundaryOptions& o, const PatternOptions& po, PatternIndicator indicator,
               bool swapped)
      : p_(p), o_(o), po_(po), indicator_(indicator), swapped_(swapped),
        d1_(direction_of(swapped ? o.y_muscles : o.x_muscles)), d2_(direction_of(swapped ? o.x_muscles : o.y_muscles)) {}

  PatternIndicator traced() const { return indicator_; }
  /// (a_x, a_y) of (μ1, μ2), and back.
  std::pair<double, double> plane(double m1, double m2) const { return swapped_ ? std::pair{m2, m1} : std::pair{m1, m2}; }
  std::pair<double, double> params(double ax, double ay) const { return plane(ax, ay); }

  int size() const override { return p_.size(); }
  void residual(const Eigen::VectorXd& x, double m1, double m2, Eigen::VectorXd& F) override {
    set(m1, m2);
    p_.residual(x, 0.0, F);
  }
  double residual_norm(const Eigen::VectorXd& x, double m1, double m2, const Eigen::VectorXd& F) override {
    set(m1, m2);
    return p_.residual_norm(x, 0.0, F);
  }
  bool accept(const Eigen::VectorXd& x, double m1, double m2, const Eigen::VectorXd& F, double tol,
              const Eigen::VectorXd& dx) override {
    set(m1, m2);
    return p_.accept(x, 0.0, F, tol, dx);
  }
  double indicator(const Eigen::VectorXd& x, double m1, double m2) override {
    try {
      return indicators(x, m1, m2)[indicator_].value_m;
    } catch (const InvalidInput&) {
      return NAN;  // a trial state without a beam section (a wild predictor): a failed step
    }
  }
  double indicator_scale() const override { return kIndicatorScale_m; }
  bool linearize(const Eigen::VectorXd& x, double m1, double m2) override {
    set(m1, m2);
    const bool ok = p_.linearize(x, 0.0);
    p_.activation_derivative(d1_, F1_);
    p_.activation_derivative(d2_, F2_);
    gx_.setZero(size());
    try {
      gradient(indicators(x, m1, m2)[indicator_], x, gx_);
    } catch (const InvalidInput&) {
      gx_.setConstant(NAN);
    }
    return ok && gx_.allFinite();
  }
  void parameter_derivatives(Eigen::VectorXd& F1, Eigen::VectorXd& F2) override {
    F1 = F1_;
    F2 = F2_;
  }
  void indicator_gradient(Eigen::VectorXd& gx, double& g1, double& g2) override {
    gx = gx_;
    g1 = g2 = 0.0;  // the gap samples depend on the activations only through the state
  }
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& y) override { p_.solve(b, y); }
  bool jacobian(Eigen::SparseMatrix<double>& J) override { return p_.jacobian(J); }
  /// The state counts 100 times less than in a sweep, so that steps are measured in activation.
  Eigen::VectorXd weights() const override { return 0.01 * p_.weights(); }

  PatternIndicators indicators(const Eigen::VectorXd& x, double m1, double m2) {
    set(m1, m2);
    const BeamSolution shape = p_.shape(x, 0.0);
    return pattern_indicators(shape.pattern_s, shape.pattern_gap_m, po_);
  }
  /// The gradient of an indicator with respect to the state, its attaining samples frozen (a
  /// generalised derivative: semi-smooth Newton across a change of the attaining sample), at
  /// the parameters of the last set().
  void gradient(const IndicatorValue& v, const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    g.setZero(size());
    Eigen::VectorXd gs;
    for (int t = 0; t < 2; ++t)
      if (v.sample[t] >= 0) {
        GlottalFrame(p_).sample_gap_gradient(x, 0.0, v.sample[t], gs);
        g += v.coefficient[t] * gs;
      }
  }
  /// dx/dμ1 = −F_x⁻¹ F_μ1 and dx/dμ2 with the last linearisation (two back-solves).
  void state_derivatives(Eigen::VectorXd& d1, Eigen::VectorXd& d2) {
    p_.solve(-F1_, d1);
    p_.solve(-F2_, d2);
  }

  static constexpr double kIndicatorScale_m = 1e-4;  // the closure threshold's size

private:
  CoupledProblem& p_;
  const BoundaryOptions& o_;
  PatternOptions po_;
  PatternIndicator indicator_;
  bool swapped_;
  Activations d1_, d2_;
  Eigen::VectorXd F1_, F2_, gx_;
  double m1_ = NAN, m2_ = NAN;
  void set(double m1, double m2) {
    if (m1 == m1_ && m2 == m2_) return;
    m1_ = m1;
    m2_ = m2;
    const auto [ax, ay] = plane(m1, m2);
    const Activations a = plane_activations(o_, ax, ay);
    p_.set_path({a, a});
  }
};

/// The second equation of a point solve on the traced level set: another indicator's level set
/// (a junction of two boundaries) or a fixed μ1 or μ2 (a box edge, a grid line).
struct SecondCondition {
  enum class Kind { indicator, mu1, mu2 } kind = Kind::mu2;
  PatternIndicator other = PatternIndicator::closure;
  double value = 0;  ///< the fixed μ [-]
};

/// The patterns on the two sides of the traced indicator's level set at a point (x; μ1, μ2)
/// with indicators `ind`: where every other indicator is clearly away from zero, those the
/// traced one's sign gives; where another is within kAmbiguous_m of zero (a junction nearby,
/// or two indicators vanishing together, as the closure and anterior ones where the largest
/// gap is anterior), the patterns of the solution a step η off the level set along its normal
/// n ∝ ∇_μ g, g_μi = g_x · dx/dμi, the state there predicted to first order from the problem's
/// last linearisation (the corrector's, at most one step away: two back-solves, no new
/// factorisation). False when the offset states have no beam section.
bool side_patterns(PlaneProblem& pp, const Eigen::VectorXd& x, double m1, double m2, const PatternIndicators& ind,
                   Pattern& from, Pattern& to);

/// Newton on F(x; μ1, μ2) = 0, g(x; μ) = 0 (the traced indicator) and the second condition, for
/// (x, μ1, μ2), from a guess: per iteration one linearisation and three back-solves,
/// Δx = −F_x⁻¹ (F + F_μ1 Δμ1 + F_μ2 Δμ2) with (Δμ1, Δμ2) from the two scalar equations
/// linearised (the indicators' attaining samples frozen). Converged when the residual norm is
/// within `tol` (the continuation's test, max(‖F‖, |g|/scale, |h|/scale)).
bool point_on_level_set(PlaneProblem& pp, const SecondCondition& second, Eigen::VectorXd& x, double& m1, double& m2,
                        double tol, int& linearizations, int& residuals);

}  // namespace vfbeam::maps_detail
