#include "vfbeam/core/posture_model.hpp"

#include <algorithm>
#include <cmath>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam {

void Activations::validate() const {
  require_in_closed("a_lca", lca, 0.0, 1.0);
  require_in_closed("a_ia", ia, 0.0, 1.0);
  require_in_closed("a_pca", pca, 0.0, 1.0);
  require_in_closed("a_ct", ct, 0.0, 1.0);
  require_in_closed("a_ta", ta, 0.0, 1.0);
}

PostureModel::PostureModel(PostureParameters params, PostureModelOptions options)
    : params_(std::move(params)), options_(options) {}

void PostureModel::set_vocal_process_load(const VocalProcessLoad& load) {
  load.validate();
  load_ = load;
}

JointState<double> PostureModel::joints_of(const PostureState& y) {
  using I = PostureStateIndex;
  return {y[I::xi_a], y[I::psi_a], y[I::theta_a], y[I::eps_t], y[I::eps_r]};
}

PostureState PostureModel::steady_state_of(const JointState<double>& q, const Activations& a) const {
  PostureState y = PostureState::Zero();
  y[0] = q.xi_a;
  y[2] = q.psi_a;
  y[4] = q.theta_a;
  y[6] = q.eps_t;
  y[8] = q.eps_r;
  const auto e = posture::tissue_strains(params_, q);
  const auto act = a.per_tissue();
  for (int m = 0; m < kTissues; ++m) {
    const TissueParameters& t = params_.tissue[m];
    const double sa = posture::active_stress(t, act[m], e[m]);
    y[10 + m] = posture::passive_stress(t, e[m]) + sa;
    y[17 + m] = sa;
  }
  return y;
}

void PostureModel::dynamics(const PostureState& y, const Activations& a, PostureState& dydt) const {
  const PostureParameters& p = params_;
  const JointState<double> q = joints_of(y);
  const auto e = posture::tissue_strains(p, q);
  const auto act = a.per_tissue();
  std::array<double, kTissues> F;
  for (int m = 0; m < kTissues; ++m) {
    const TissueParameters& t = p.tissue[m];
    const double sy = y[10 + m], si = y[17 + m];
    // Kelvin model (docs/posture.md §3.3, Titze 2006 eqs. 2.64–2.65) with zero strain rate.
    dydt[10 + m] = (-sy + si + posture::passive_stress(t, e[m])) / t.tau_s_s;
    dydt[17 + m] = (-si + posture::active_stress(t, act[m], e[m])) / t.tau_i_s;
    F[m] = t.area_m2 * sy;
  }
  auto r = posture::joint_balance(p, q, F, options_);
  posture::add_vocal_process_load(p, q, load_, r);  // docs/variants.md §2
  const double xi02 = posture::xi02_at(p, q.xi_a, q.theta_a);
  const double tau_ar = xi02 > 0.0 ? p.tau_ar0_s : 10.0 * p.tau_ar0_s;  // docs/posture.md §7.3
  dydt[0] = y[1];
  dydt[1] = (r[0] - 80.0 * p.tau_ax_s * y[1]) / p.M_a_kg;
  dydt[2] = y[3];
  dydt[3] = (r[1] - 250.0 * p.tau_ay_s * y[3]) / p.M_a_kg;
  dydt[4] = y[5];
  dydt[5] = (r[2] - 0.01 * tau_ar * y[5]) / p.I_a_kg_m2;
  dydt[6] = y[7];
  dydt[7] = (r[4] - 1000.0 * p.tau_t_s * p.Lg0_m * y[7]) / (p.M_t_kg * p.Lg0_m);
  dydt[8] = y[9];
  dydt[9] = (p.h_ta_m / (p.I_r_kg_m2 * p.Lg0_m)) *
            (r[3] - 0.1 * p.tau_r_s * (p.Lg0_m / p.h_ta_m) * y[9]);
}

PostureOutputs PostureModel::outputs(const JointState<double>& q) const {
  const PostureParameters& p = params_;
  PostureOutputs o;
  o.strain_t = q.eps_t;
  o.strain_r = q.eps_r;
  o.strain_a = posture::adductory_strain(p, q);
  o.strain = o.strain_t + o.strain_r + o.strain_a;
  o.xi02 = posture::xi02_at(p, q.xi_a, q.theta_a);
  o.psi02 = posture::psi02(p, q);
  o.theta_a = q.theta_a;
  o.xi_a = q.xi_a;
  o.psi_a = q.psi_a;
  o.length = p.Lg0_m * (1.0 + o.strain);
  o.theta_g = posture::glottal_half_angle(p, q);
  o.glottic_angle_deg = 2.0 * o.theta_g * 180.0 / M_PI;
  // PGO trapezoid (docs/posture.md §9.4), including its documented quirk: the product of two negative
  // factors gives a spurious positive area.
  const double xi_c = p.T_pgo_m * std::tan(1e-4);
  const double width = p.xi_pgo_m + q.xi_a;
  o.pgo_area = std::max(0.0, std::min(o.xi02 + width, o.xi02 + width + xi_c) * (o.psi02 - p.psi_pgo_m));
  o.strain_ct = posture::tissue_strains(p, q)[3];
  return o;
}

}  // namespace vfbeam
