#include "vfbeam/core/section.hpp"

#include <cmath>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam {

void BeamLoad::validate() const {
  if (!std::isfinite(strain) || !(1.0 + strain > 0.0))
    throw InvalidInput("strain", format_value(strain), "(-1, inf) (1 + strain must be > 0)");
  require_in_closed("strain", strain, -1.0, 10.0);
  require_in_closed("theta_g", theta_g_rad, -1.5, 1.5);
  require_in_closed("a_ta", a_ta, 0.0, 1.0);
}

SectionProperties compute_section(const BeamParameters& p, const BeamLoad& load) {
  constexpr int muc = 0, lig = 1, ta = 2;
  SectionProperties s;
  const double eps = load.strain;
  s.strain = eps;
  s.length_m = (1.0 + eps) * p.L0_m;
  for (Layer l : kLayers) {
    const int i = static_cast<int>(l);
    const LayerParameters& lp = p.layers[i];
    s.depth_m[i] = lp.area_m2 / p.b_m;
    s.inertia_m4[i] = p.b_m * std::pow(s.depth_m[i], 3) / 12.0;
    s.modulus_Pa[i] = lp.law.tangent_modulus_Pa(eps);
    s.stress0_Pa[i] = lp.law.stress_Pa(eps, l == Layer::ta ? load.a_ta : 0.0);
    s.force0_N[i] = lp.area_m2 * s.stress0_Pa[i];
  }
  const auto& d = s.depth_m;
  s.centre_m[ta] = d[ta] / 2.0;
  s.centre_m[lig] = d[ta] + d[lig] / 2.0;
  s.centre_m[muc] = d[ta] + d[lig] + d[muc] / 2.0;
  s.r_c_m = s.centre_m[lig];

  // l_i and α_i (paper, before eq. UBarToW).
  std::array<double, 3> EA{};
  double sumEA = 0.0, sumEAr = 0.0;
  for (int i = 0; i < 3; ++i) {
    EA[i] = s.modulus_Pa[i] * p.layers[i].area_m2;
    sumEA += EA[i];
    sumEAr += EA[i] * s.centre_m[i];
  }
  s.neutral_axis_m = sumEAr / sumEA;
  const double l_lig = (d[lig] + d[muc]) / 2.0;
  const double l_ta = (d[ta] + 2.0 * d[lig] + d[muc]) / 2.0;
  const double l_muc = (l_lig * EA[lig] + l_ta * EA[ta]) / sumEA;
  s.alpha_m[muc] = -l_muc;
  s.alpha_m[lig] = l_lig - l_muc;
  s.alpha_m[ta] = l_ta - l_muc;

  double mu = 0.0, Mc0 = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double arm = s.r_c_m - s.centre_m[i];
    mu += s.modulus_Pa[i] * s.inertia_m4[i] + arm * EA[i] * s.alpha_m[i];  // eq. (Muc)
    Mc0 += arm * s.force0_N[i];                                            // eq. (M0)
  }
  s.mu_c_N_m2 = (1.0 + eps) * mu;
  s.Mc0_N_m = Mc0;
  s.M_ta_N_m = -(d[ta] + d[lig]) / 2.0 * s.force0_N[ta];    // eq. (TildeMta)
  s.M_muc_N_m = (d[muc] + d[lig]) / 2.0 * s.force0_N[muc];  // eq. (TildeMmuc)
  s.M_r_N_m = p.K_r_N_m_per_rad * (p.theta0_rad - load.theta_g_rad);  // eq. (TildeMr)
  // docs/variants.md §1.1: S = κ (1 + ε̄) Σ E_i A_i / (2 (1 + ν)).
  s.shear_stiffness_N = p.shear_correction * (1.0 + eps) * sumEA / (2.0 * (1.0 + p.poisson));
  s.shear_parameter = 12.0 * s.mu_c_N_m2 / (s.shear_stiffness_N * s.length_m * s.length_m);
  return s;
}

SectionLoadDerivatives section_load_derivatives(const BeamParameters& p, const BeamLoad& load,
                                                const SectionProperties& s) {
  constexpr int muc = 0, lig = 1, ta = 2;
  const double eps = load.strain;
  SectionLoadDerivatives d;
  d.dL_dstrain_m = p.L0_m;
  d.dMr_dtheta_N_m_per_rad = -p.K_r_N_m_per_rad;
  // The geometry (d_i, r_i, I_i, r_c, l_lig, l_ta) does not depend on the load; the moduli
  // E_i(ε̄) do, and with them l_muc and the α_i.
  std::array<double, 3> EA{}, dEA{};
  double sumEA = 0.0, dsumEA = 0.0;
  for (int i = 0; i < 3; ++i) {
    EA[i] = s.modulus_Pa[i] * p.layers[i].area_m2;
    dEA[i] = p.layers[i].law.tangent_modulus_slope_Pa(eps) * p.layers[i].area_m2;
    sumEA += EA[i];
    dsumEA += dEA[i];
  }
  const auto& dp = s.depth_m;
  const double l_lig = (dp[lig] + dp[muc]) / 2.0;
  const double l_ta = (dp[ta] + 2.0 * dp[lig] + dp[muc]) / 2.0;
  const double l_muc = (l_lig * EA[lig] + l_ta * EA[ta]) / sumEA;
  const double dl_muc = (l_lig * dEA[lig] + l_ta * dEA[ta]) / sumEA - l_muc * dsumEA / sumEA;
  double m = 0.0, dm = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double arm = s.r_c_m - s.centre_m[i];
    const double dE = p.layers[i].law.tangent_modulus_slope_Pa(eps);
    m += s.modulus_Pa[i] * s.inertia_m4[i] + arm * EA[i] * s.alpha_m[i];
    dm += dE * s.inertia_m4[i] + arm * (dEA[i] * s.alpha_m[i] - EA[i] * dl_muc);  // dα_i = −dl_muc
    d.dMc0_dstrain_N_m += arm * EA[i];  // dσ̄_i/dε = E_i
  }
  d.dmu_dstrain_N_m2 = m + (1.0 + eps) * dm;
  d.dS_dstrain_N = p.shear_correction * (sumEA + (1.0 + eps) * dsumEA) / (2.0 * (1.0 + p.poisson));
  d.dMc0_da_ta_N_m = (s.r_c_m - s.centre_m[ta]) * p.layers[ta].area_m2 * p.layers[ta].law.sigma_a_max_Pa;
  return d;
}

double bending_stiffness_neutral_axis(const BeamParameters& p, const SectionProperties& s,
                                      double strain) {
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double dr = s.centre_m[i] - s.neutral_axis_m;
    sum += s.modulus_Pa[i] * (s.inertia_m4[i] + p.layers[i].area_m2 * dr * dr);
  }
  return (1.0 + strain) * sum;
}

}  // namespace vfbeam
