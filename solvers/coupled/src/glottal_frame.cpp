// The glottal frame of a CoupledProblem's states: material points and the half-gap at given
// x1, with their state gradients (glottal_frame.hpp); and CoupledProblem's deprecated forwards.
#include "vfbeam/solvers/coupled/glottal_frame.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "vfbeam/solvers/coupled/coupled_problem.hpp"
#include "vfbeam/solvers/posture/posture_static_solver.hpp"

namespace vfbeam {

struct GlottalFrame::Context {
  double c = 1, sn = 0;  // cos θ_G, sin θ_G
  double h = 0;          // element size [m]
  bool gradients = false;
  double dh_de = 0, dphi_de = 0;            // dh/dε̄ [m], dΦ_e/dε̄ [-]
  Eigen::Matrix<double, 1, 5> de, dth;      // ∂ε̄/∂q, ∂θ_G/∂q
};

GlottalFrame::Context GlottalFrame::context(const Eigen::VectorXd& x, double lambda, bool gradients) {
  const JointState<double> q = CoupledProblem::joints(x);
  const PostureOutputs o = p_.posture_.outputs(q);
  const BeamLoad load = p_.load_of(o, lambda);
  const SectionProperties sec = compute_section(p_.settings_.beam, load);
  p_.set_beam(load, &sec);
  Context c;
  const double th = std::atan(p_.beam_.tan_theta_g());
  c.c = std::cos(th);
  c.sn = std::sin(th);
  c.h = p_.beam_.element_size_m();
  c.gradients = gradients;
  if (!gradients) return c;
  const SectionLoadDerivatives sd = section_load_derivatives(p_.settings_.beam, load, sec);
  posture_drive_gradients(p_.posture_, q, c.de, c.dth);
  c.dh_de = sd.dL_dstrain_m / p_.beam_.elements();
  const double phi = p_.beam_.element_shear_parameter();
  if (phi != 0.0)
    c.dphi_de = phi * (sd.dmu_dstrain_N_m2 / sec.mu_c_N_m2 - sd.dS_dstrain_N / sec.shear_stiffness_N - 2.0 * c.dh_de / c.h);
  return c;
}

void GlottalFrame::point_in(const Context& c, const Eigen::VectorXd& x, int e, double xi, GlottalFramePoint& p) const {
  // x1 = x c + w s, x2 = x s − w c at x = (e + ξ) h, h = L0 (1 + ε̄)/N, w = Σ N_j(ξ; h, Φ_e) u_e,j.
  const std::array<double, 4> ue = p_.beam_.element_dofs(x.tail(p_.beam_.unknowns()), e);
  const Cubic wc = p_.beam_.deflection_cubic(ue);
  const double xk = (e + xi) * c.h, w = wc(xi), dw = wc.derivative(xi) / c.h;
  p.x1_m = xk * c.c + w * c.sn;
  p.x2_m = xk * c.sn - w * c.c;
  p.dx1_dx = c.c + dw * c.sn;
  p.dx2_dx = c.sn - dw * c.c;
  if (!c.gradients) return;
  std::array<double, 4> dN_dh{}, dN_dphi{};
  const std::array<double, 4> Nv = p_.beam_.shape_functions(xi, &dN_dh, &dN_dphi);
  double dw_dh = 0, dw_dphi = 0;
  for (int j = 0; j < 4; ++j) {
    dw_dh += dN_dh[j] * ue[j];
    dw_dphi += dN_dphi[j] * ue[j];
  }
  const double dx_de = (e + xi) * c.dh_de, dw_de = dw_dh * c.dh_de + dw_dphi * c.dphi_de;
  const double dx1_dth = -xk * c.sn + w * c.c, dx2_dth = xk * c.c + w * c.sn;
  const double dx1_de = c.c * dx_de + c.sn * dw_de, dx2_de = c.sn * dx_de - c.c * dw_de;
  p.grad_x1.setZero(p_.size());
  p.grad_x2.setZero(p_.size());
  p.grad_x1.head(5) = (dx1_dth * c.dth + dx1_de * c.de).transpose();
  p.grad_x2.head(5) = (dx2_dth * c.dth + dx2_de * c.de).transpose();
  for (int j = 0; j < 4; ++j) {
    const int gj = p_.beam_.free_index(2 * e + j);
    if (gj < 0) continue;
    p.grad_x1[5 + gj] += c.sn * Nv[j];
    p.grad_x2[5 + gj] += -c.c * Nv[j];
  }
}

double GlottalFrame::end_slope_in(const Context& c, const Eigen::VectorXd& x, Eigen::VectorXd* grad) const {
  const int e = p_.beam_.elements() - 1;
  const std::array<double, 4> ue = p_.beam_.element_dofs(x.tail(p_.beam_.unknowns()), e);
  // The shape functions are cubics in ξ: their derivative at ξ = 1 from the values at 1, 2/3,
  // 1/3 and 0 is exact, N'(1) = (11 N(1) − 18 N(2/3) + 9 N(1/3) − 2 N(0)) / 2; so are those of
  // their h- and Φ-derivatives.
  static constexpr std::array<double, 4> xs{1.0, 2.0 / 3.0, 1.0 / 3.0, 0.0}, ws{5.5, -9.0, 4.5, -1.0};
  std::array<double, 4> Np{}, Np_h{}, Np_phi{};
  for (std::size_t i = 0; i < 4; ++i) {
    std::array<double, 4> dh{}, dphi{};
    const std::array<double, 4> Nv = p_.beam_.shape_functions(xs[i], &dh, &dphi);
    for (std::size_t j = 0; j < 4; ++j) {
      Np[j] += ws[i] * Nv[j];
      Np_h[j] += ws[i] * dh[j];
      Np_phi[j] += ws[i] * dphi[j];
    }
  }
  double wxi = 0, wxi_de = 0;
  for (std::size_t j = 0; j < 4; ++j) {
    wxi += Np[j] * ue[j];
    wxi_de += (Np_h[j] * c.dh_de + Np_phi[j] * c.dphi_de) * ue[j];
  }
  const double wp = wxi / c.h;
  const double th = std::atan2(c.sn, c.c), s = std::tan(th - std::atan(wp));
  if (grad && c.gradients) {
    const double k = 1.0 + s * s, kw = k / (1.0 + wp * wp);
    const double dwp_de = wxi_de / c.h - wxi / (c.h * c.h) * c.dh_de;
    grad->setZero(p_.size());
    grad->head(5) = (k * c.dth - kw * dwp_de * c.de).transpose();
    for (std::size_t j = 0; j < 4; ++j) {
      const int gj = p_.beam_.free_index(2 * e + static_cast<int>(j));
      if (gj >= 0) (*grad)[5 + gj] += -kw * Np[j] / c.h;
    }
  }
  return s;
}

void GlottalFrame::point(const Eigen::VectorXd& x, double lambda, int e, double xi, GlottalFramePoint& p,
                         bool gradients) {
  const Context c = context(x, lambda, gradients);
  point_in(c, x, e, xi, p);
}

void GlottalFrame::half_gaps_at(const Eigen::VectorXd& x, double lambda, const std::vector<double>& x1_m,
                                Eigen::VectorXd& gap_m, Eigen::MatrixXd* grad, int* beyond_end) {
  const Context c = context(x, lambda, grad != nullptr);
  const int N = p_.beam_.elements();
  const Eigen::VectorXd u = x.tail(p_.beam_.unknowns());
  // x1 at the nodes: the bracket of each position.
  std::vector<double> node_x1(N + 1);
  for (int k = 0; k <= N; ++k) {
    const std::array<double, 4> ue = p_.beam_.element_dofs(u, std::min(k, N - 1));
    const double w = k < N ? ue[0] : ue[2];
    node_x1[k] = k * c.h * c.c + w * c.sn;
  }
  gap_m.resize(static_cast<Eigen::Index>(x1_m.size()));
  if (grad) grad->setZero(static_cast<Eigen::Index>(x1_m.size()), p_.size());
  if (beyond_end) *beyond_end = 0;
  GlottalFramePoint p;
  for (std::size_t i = 0; i < x1_m.size(); ++i) {
    const double target = x1_m[i];
    int e = N - 1;
    double xi = 1.0;
    const bool beyond = target > node_x1[N];
    if (beyond) {
      if (beyond_end) ++*beyond_end;
    } else {
      const auto it = std::upper_bound(node_x1.begin(), node_x1.end(), target);
      e = std::clamp(static_cast<int>(it - node_x1.begin()) - 1, 0, N - 1);
      // x1(ξ) on [0, 1] by safeguarded Newton: bisection keeps the bracket.
      double lo = 0.0, hi = 1.0;
      xi = std::clamp((target - node_x1[e]) / (node_x1[e + 1] - node_x1[e]), 0.0, 1.0);
      if (!std::isfinite(xi)) xi = 0.5;
      for (int it2 = 0; it2 < 60; ++it2) {
        point_in(Context{c.c, c.sn, c.h, false, 0, 0, {}, {}}, x, e, xi, p);
        const double f = p.x1_m - target;
        if (std::abs(f) <= 1e-15 * c.h * N) break;
        (f < 0 ? lo : hi) = xi;
        double next = xi - f / (p.dx1_dx * c.h);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (hi - lo < 1e-15) break;
        xi = next;
      }
    }
    point_in(c, x, e, xi, p);
    if (!beyond) {
      gap_m[static_cast<Eigen::Index>(i)] = p.x2_m;
      if (grad) grad->row(static_cast<Eigen::Index>(i)) = (p.grad_x2 - (p.dx2_dx / p.dx1_dx) * p.grad_x1).transpose();
      continue;
    }
    // Along the end's tangent: x2 = x2(L) + s (x1 − x1(L)).
    Eigen::VectorXd grad_s;
    const double s = end_slope_in(c, x, grad ? &grad_s : nullptr), d = target - p.x1_m;
    gap_m[static_cast<Eigen::Index>(i)] = p.x2_m + s * d;
    if (grad) grad->row(static_cast<Eigen::Index>(i)) = (p.grad_x2 - s * p.grad_x1 + d * grad_s).transpose();
  }
}

void GlottalFrame::sample_gap_gradient(const Eigen::VectorXd& x, double lambda, int k, Eigen::VectorXd& grad) {
  const int N = p_.settings_.elements;
  GlottalFramePoint p;
  point(x, lambda, std::min(k / 2, N - 1), k >= 2 * N ? 1.0 : 0.5 * (k % 2), p, true);
  grad = std::move(p.grad_x2);
}

void CoupledProblem::sample_gap_gradient(const Eigen::VectorXd& x, double lambda, int k, Eigen::VectorXd& grad) {
  GlottalFrame(*this).sample_gap_gradient(x, lambda, k, grad);
}

void CoupledProblem::frame_point(const Eigen::VectorXd& x, double lambda, int e, double xi, FramePoint& p,
                                 bool gradients) {
  GlottalFrame(*this).point(x, lambda, e, xi, p, gradients);
}

void CoupledProblem::half_gaps_at(const Eigen::VectorXd& x, double lambda, const std::vector<double>& x1_m,
                                  Eigen::VectorXd& gap_m, Eigen::MatrixXd* grad, int* beyond_end) {
  GlottalFrame(*this).half_gaps_at(x, lambda, x1_m, gap_m, grad, beyond_end);
}

}  // namespace vfbeam
