#include "vfbeam/core/phonation/tbcm_forces.hpp"

#include <algorithm>
#include <cmath>

namespace vfbeam::phonation {

double tbcm_spring_rest_upper(const BodyCoverParameters& p, const TbcmConstants& k, const TbcmVariant&) {
  // Both variants: the medial compression of crossed vocal processes (ξ02 < 0, to 0.05 mm) is
  // the model's pressed fold, kept (docs/phonation.md §17).
  return 0.5 * std::max(k.min_spring_rest_m, p.xi02_m);
}

double tbcm_spring_rest_lower(const BodyCoverParameters& p) { return 0.5 * tbcm_delta_lower(p); }

void tbcm_collision_forces(const BodyCoverParameters& p, const TbcmState& s, const TbcmGeometry& g,
                           const TbcmConstants& k, const TbcmVariant& v, double& F_u_col, double& F_l_col) {
  const double h_u = k.collision_factor * p.k_u_N_m, h_l = k.collision_factor * p.k_l_N_m;
  const double rho_u = g.alpha_u * g.delta_u_m / 2.0;
  const double rho_l = v.reference_compatible ? rho_u : g.alpha_l * g.delta_l_m / 2.0;
  const double c_u = s.x_u_m - g.delta_u_m / 2.0 + rho_u;
  const double c_l = s.x_l_m - g.delta_l_m / 2.0 + g.alpha_l * g.delta_l_m / 2.0;
  F_u_col = -h_u * g.alpha_u * (c_u + k.eta_col_m2 * c_u * (c_u * c_u + rho_u * rho_u));
  F_l_col = -h_l * g.alpha_l * (c_l + k.eta_col_m2 * c_l * (c_l * c_l + rho_l * rho_l));
}

TbcmForces tbcm_forces(const BodyCoverParameters& p, const TbcmState& s, const TbcmGeometry& g,
                       const DrivingPressures& d, const TbcmConstants& k, const TbcmVariant& v) {
  double F_u_col = 0, F_l_col = 0;
  tbcm_collision_forces(p, s, g, k, v, F_u_col, F_l_col);
  return tbcm_forces(p, s, g, d, k, tbcm_spring_rest_upper(p, k, v), tbcm_spring_rest_lower(p), F_u_col, F_l_col);
}

TbcmForces tbcm_forces(const BodyCoverParameters& p, const TbcmState& s, const TbcmGeometry& g,
                       const DrivingPressures& d, const TbcmConstants& k, double rest_u, double rest_l,
                       double F_u_col, double F_l_col) {
  // Elastic (§5.1).
  const double s_u = s.x_u_m - rest_u;
  const double s_l = s.x_l_m - rest_l;
  const double s_b = s.x_b_m - k.x_b0_m;
  const double du = s_u - s_b, dl = s_l - s_b;
  const double F_ku = -p.k_u_N_m * (du + k.eta_m2 * du * du * du);
  const double F_kl = -p.k_l_N_m * (dl + k.eta_m2 * dl * dl * dl);
  const double F_kb = -p.k_b_N_m * (s_b + k.eta_m2 * s_b * s_b * s_b);
  const double F_kc = -p.k_c_N_m * (s_l - s_u);
  // Damping (§5.2): critical damping added in proportion to the contact fraction.
  const double zeta_u = k.zeta_u + k.zeta_contact * g.alpha_u;
  const double zeta_l = k.zeta_l + k.zeta_contact * g.alpha_l;
  const double d_u = 2.0 * zeta_u * std::sqrt(p.m_u_kg * p.k_u_N_m);
  const double d_l = 2.0 * zeta_l * std::sqrt(p.m_l_kg * p.k_l_N_m);
  const double d_b = 2.0 * k.zeta_b * std::sqrt(p.m_b_kg * p.k_b_N_m);
  const double F_du = -d_u * (s.v_u_m_s - s.v_b_m_s);
  const double F_dl = -d_l * (s.v_l_m_s - s.v_b_m_s);
  const double F_db = -d_b * s.v_b_m_s;
  // Collision (§5.4) and aerodynamic forces (§5.5).
  TbcmForces f;
  f.F_u_col_N = F_u_col;
  f.F_l_col_N = F_l_col;
  const double F_eu = (1.0 - g.alpha_u) * p.L_g_m * p.T_u_m * d.P_u_Pa;
  const double F_el = (1.0 - g.alpha_l) * p.L_g_m * p.T_l_m * d.P_l_Pa;
  // Equations of motion (§5.3).
  f.acc_u_m_s2 = (F_ku + F_du - F_kc + F_eu + f.F_u_col_N) / p.m_u_kg;
  f.acc_l_m_s2 = (F_kl + F_dl + F_kc + F_el + f.F_l_col_N) / p.m_l_kg;
  f.acc_b_m_s2 = (F_kb + F_db - (F_ku + F_du + F_kl + F_dl)) / p.m_b_kg;
  return f;
}

}  // namespace vfbeam::phonation
