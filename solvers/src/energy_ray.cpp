#include "vfbeam/solvers/energy_ray.hpp"

#include <array>

namespace vfbeam {
namespace {

/// The Bernstein coefficients of a cubic on [0, 1]: its values lie within their range.
std::array<double, 4> bernstein(const Cubic& c) {
  const double b0 = c.c0, b1 = c.c0 + c.c1 / 3.0, b3 = c.c0 + c.c1 + c.c2 + c.c3;
  const double b2 = b3 - (c.c1 + 2.0 * c.c2 + 3.0 * c.c3) / 3.0;
  return {b0, b1, b2, b3};
}

bool all_at_most_zero(const std::array<double, 4>& b) {
  return b[0] <= 0.0 && b[1] <= 0.0 && b[2] <= 0.0 && b[3] <= 0.0;
}

bool all_positive(const std::array<double, 4>& b) {
  return b[0] > 0.0 && b[1] > 0.0 && b[2] > 0.0 && b[3] > 0.0;
}

Cubic plus(const Cubic& g, double alpha, const Cubic& d) {
  return {g.c0 + alpha * d.c0, g.c1 + alpha * d.c1, g.c2 + alpha * d.c2, g.c3 + alpha * d.c3};
}

}  // namespace

void EnergyRay::set(const HermiteBeam& beam, const Eigen::VectorXd& u, const Eigen::VectorXd& du, double pi,
                    double slope) {
  h_ = beam.element_size_m();
  K_col_ = beam.contact_stiffness();
  elements_.clear();
  for (int e = 0; e < beam.elements(); ++e) {
    const Cubic g = beam.overlap_cubic(beam.deflection_cubic(beam.element_dofs(u, e)), e);
    const Cubic d = beam.deflection_cubic(beam.element_dofs(du, e));
    // For α ∈ [0, 1] the overlap's Bernstein coefficients are convex combinations of those at
    // α = 0 and α = 1: all ≤ 0 at both ends means no contact anywhere on the ray.
    if (all_at_most_zero(bernstein(g)) && all_at_most_zero(bernstein(plus(g, 1.0, d)))) continue;
    elements_.push_back({g, d});
  }
  pi0_ = pi;
  curvature_K_ = du.dot(beam.stiffness() * du);
  double dc_half = 0;
  contact(0.0, contact0_, dc_half);
  slope_K_ = slope - K_col_ * dc_half;
}

void EnergyRay::contact(double alpha, double& c, double& dc_half) const {
  c = dc_half = 0.0;
  for (const Element& el : elements_) {
    const Cubic g = plus(el.g, alpha, el.d);
    const std::array<double, 4> b = bernstein(g);
    if (all_at_most_zero(b)) continue;
    auto piece = [&](double pa, double pb) {
      double s0 = 0, s1 = 0;
      for (int q = 0; q < 4; ++q) {
        const double xi = pa + (pb - pa) * Gauss4::x[q];
        const double gv = g(xi), dv = el.d(xi);
        s0 += Gauss4::w[q] * gv * gv;
        s1 += Gauss4::w[q] * gv * dv;
      }
      const double len = (pb - pa) * h_;
      c += s0 * len;
      dc_half += s1 * len;
    };
    if (all_positive(b)) {
      piece(0.0, 1.0);
      continue;
    }
    const SignPieces p = sign_pieces(g);
    for (int k = 0; k + 1 < p.count; ++k) {
      const double pa = p.t[k], pb = p.t[k + 1];
      if (pb <= pa || g(0.5 * (pa + pb)) <= 0.0) continue;
      piece(pa, pb);
    }
  }
}

EnergyRay::Point EnergyRay::operator()(double alpha) const {
  double c = 0, dc_half = 0;
  contact(alpha, c, dc_half);
  Point p;
  p.phi = pi0_ + alpha * slope_K_ + 0.5 * alpha * alpha * curvature_K_ + 0.5 * K_col_ * (c - contact0_);
  p.dphi = slope_K_ + alpha * curvature_K_ + K_col_ * dc_half;
  return p;
}

}  // namespace vfbeam
