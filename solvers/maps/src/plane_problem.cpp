#include "plane_problem.hpp"

#include <algorithm>
#include <cmath>

namespace vfbeam::maps_detail {

Activations direction_of(const std::vector<Muscle>& muscles) {
  Activations d;
  for (Muscle m : muscles) d[m] = 1.0;
  return d;
}

/// The patterns on the two sides of the traced indicator's level set at a point (x; μ1, μ2)
/// with indicators `ind`: where every other indicator is clearly away from zero, those the
/// traced one's sign gives; where another is within kAmbiguous_m of zero (a junction nearby,
/// or two indicators vanishing together, as the closure and anterior ones where the largest
/// gap is anterior), the patterns of the solution a step η off the level set along its normal
/// n ∝ ∇_μ g, g_μi = g_x · dx/dμi, the state there predicted to first order from the problem's
/// last linearisation (the corrector's, at most one step away: two back-solves, no new
/// factorisation). False when the offset states have no beam section.
bool side_patterns(PlaneProblem& pp, const Eigen::VectorXd& x, double m1, double m2, const PatternIndicators& ind,
                   Pattern& from, Pattern& to) {
  constexpr double kAmbiguous_m = 1e-6, eta = 1e-5;
  const PatternIndicator k = pp.traced();
  from = pattern_with(ind, k, -1e-12);
  to = pattern_with(ind, k, 1e-12);
  bool ambiguous = false;
  for (PatternIndicator j : kPatternIndicators)
    if (j != k && std::abs(ind[j].value_m) < kAmbiguous_m) ambiguous = true;
  if (!ambiguous) return true;
  Eigen::VectorXd gx, d1, d2;
  double g1 = 0, g2 = 0;
  pp.indicator_gradient(gx, g1, g2);
  pp.state_derivatives(d1, d2);
  const double n1 = gx.dot(d1) + g1, n2 = gx.dot(d2) + g2, nn = std::hypot(n1, n2);
  if (!(nn > 0) || !std::isfinite(nn)) return true;
  for (int s = 0; s < 2; ++s) {
    const double sg = s == 0 ? -1.0 : 1.0, e1 = sg * eta * n1 / nn, e2 = sg * eta * n2 / nn;
    try {
      (s == 0 ? from : to) = pattern_of(pp.indicators(x + e1 * d1 + e2 * d2, m1 + e1, m2 + e2));
    } catch (const InvalidInput&) {
      return false;
    }
  }
  return true;
}

/// Newton on F(x; μ1, μ2) = 0, g(x; μ) = 0 (the traced indicator) and the second condition, for
/// (x, μ1, μ2), from a guess: per iteration one linearisation and three back-solves,
/// Δx = −F_x⁻¹ (F + F_μ1 Δμ1 + F_μ2 Δμ2) with (Δμ1, Δμ2) from the two scalar equations
/// linearised (the indicators' attaining samples frozen). Converged when the residual norm is
/// within `tol` (the continuation's test, max(‖F‖, |g|/scale, |h|/scale)).
bool point_on_level_set(PlaneProblem& pp, const SecondCondition& second, Eigen::VectorXd& x, double& m1, double& m2,
                        double tol, int& linearizations, int& residuals) {
  Eigen::VectorXd F, dx0, d1, d2, gx, hx, step;  // step: the last correction of x (none yet)
  double g1 = 0, g2 = 0;
  const double scale = PlaneProblem::kIndicatorScale_m;
  constexpr int kMaxIterations = 10;
  double best = INFINITY;
  int stalled = 0;  // iterations since the residual last fell to 0.9 of its best
  for (int it = 0; it <= kMaxIterations; ++it) {
    PatternIndicators ind;
    pp.residual(x, m1, m2, F);
    ++residuals;
    try {
      ind = pp.indicators(x, m1, m2);
    } catch (const InvalidInput&) {
      return false;
    }
    const double g = ind[pp.traced()].value_m;
    double h = 0;
    if (second.kind == SecondCondition::Kind::indicator) h = ind[second.other].value_m;
    const double r = std::max({pp.residual_norm(x, m1, m2, F), std::abs(g) / scale, std::abs(h) / scale});
    if (!std::isfinite(r)) return false;
    if (r <= tol && pp.accept(x, m1, m2, F, tol, step)) return true;
    if (it == kMaxIterations) break;
    if (r < 0.9 * best) {
      best = r;
      stalled = 0;
    } else if (++stalled >= 3) {
      return false;  // not converging from this guess
    }
    ++linearizations;
    if (!pp.linearize(x, m1, m2)) return false;
    pp.solve(-F, dx0);
    pp.state_derivatives(d1, d2);
    pp.indicator_gradient(gx, g1, g2);
    double a11 = gx.dot(d1), a12 = gx.dot(d2), b1 = -(g + gx.dot(dx0)), a21 = 0, a22 = 0, b2 = 0;
    switch (second.kind) {
      case SecondCondition::Kind::indicator:
        try {
          pp.gradient(ind[second.other], x, hx);
        } catch (const InvalidInput&) {
          return false;
        }
        a21 = hx.dot(d1);
        a22 = hx.dot(d2);
        b2 = -(h + hx.dot(dx0));
        break;
      case SecondCondition::Kind::mu1: a21 = 1; b2 = second.value - m1; break;
      case SecondCondition::Kind::mu2: a22 = 1; b2 = second.value - m2; break;
    }
    const double det = a11 * a22 - a12 * a21;
    if (!(std::abs(det) > 0) || !std::isfinite(det)) return false;
    double dm1 = (b1 * a22 - a12 * b2) / det, dm2 = (a11 * b2 - a21 * b1) / det;
    // A step of more than 0.05 in activation is shortened (the indicators' kinks).
    const double big = std::max(std::abs(dm1), std::abs(dm2)), cut = big > 0.05 ? 0.05 / big : 1.0;
    dm1 *= cut;
    dm2 *= cut;
    step = cut * dx0 + dm1 * d1 + dm2 * d2;
    x += step;
    m1 += dm1;
    m2 += dm2;
    if (!x.allFinite()) return false;
  }
  return false;
}

}  // namespace vfbeam::maps_detail
