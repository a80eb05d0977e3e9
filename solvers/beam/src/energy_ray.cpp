#include "vfbeam/solvers/beam/energy_ray.hpp"

namespace vfbeam {
namespace {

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
    if (bernstein_nonpositive(bernstein(g)) && bernstein_nonpositive(bernstein(plus(g, 1.0, d)))) continue;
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
    for_each_positive_piece(g, [&](double pa, double pb) {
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
    });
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
