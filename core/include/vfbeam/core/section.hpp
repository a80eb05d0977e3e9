#pragma once
/// \file section.hpp
/// Section quantities of the composite beam linearised about the nominal strain ε̄
/// (paper Section 2): layer geometry, moduli, nominal forces, the composite bending
/// stiffness μ_c (eq. Muc), the nominal moment M_c,0 (eq. M0) and the induced moments
/// M̃_ta, M̃_muc (eqs. TildeMta, TildeMmuc) and M̃_r (eq. TildeMr).
#include <array>

#include "vfbeam/core/beam_parameters.hpp"

namespace vfbeam {

/// The load case that drives one beam solve.
struct BeamLoad {
  double strain = 0.0;      ///< nominal strain ε̄ [-], must satisfy 1 + ε̄ > 0
  double theta_g_rad = 0.0; ///< glottal half-angle θ_G [rad]
  double a_ta = 0.0;        ///< TA activation in the beam's constitutive law [-], in [0, 1]

  /// Throws InvalidInput ("strain", "theta_g", "a_ta") when out of range.
  void validate() const;
};

struct SectionProperties {
  double strain = 0.0;                   ///< the nominal strain ε̄ of the load [-]
  double length_m = 0.0;                 ///< deformed length L = (1+ε̄) L0, eq. (VFElongation) [m]
  std::array<double, 3> depth_m{};       ///< d_i = A_i / b [m]
  std::array<double, 3> centre_m{};      ///< r_i, layer centres from the TA base [m]
  std::array<double, 3> inertia_m4{};    ///< I_i = b d_i³ / 12 [m⁴]
  std::array<double, 3> modulus_Pa{};    ///< E_i, tangent modulus at ε̄ [Pa]
  std::array<double, 3> stress0_Pa{};    ///< σ_i,0 = σ̄_i(ε̄) [Pa]
  std::array<double, 3> force0_N{};      ///< F_i,0 = A_i σ_i,0, eq. (NominalForces) [N]
  std::array<double, 3> alpha_m{};       ///< α_i with ū'_i = α_i w'', eq. (UBarToW) [m]
  double r_c_m = 0.0;                    ///< reference point r_c = r_lig [m]
  double neutral_axis_m = 0.0;           ///< modulus-weighted neutral axis r_n [m]
  double mu_c_N_m2 = 0.0;                ///< composite bending stiffness μ_c, eq. (Muc) [N·m²]
  double Mc0_N_m = 0.0;                  ///< nominal moment M_c,0, eq. (M0) [N·m]
  double M_ta_N_m = 0.0;                 ///< M̃_ta, eq. (TildeMta) [N·m]
  double M_muc_N_m = 0.0;                ///< M̃_muc, eq. (TildeMmuc) [N·m]
  double M_r_N_m = 0.0;                  ///< M̃_r = K_r (θ0 − θ_G), eq. (TildeMr) [N·m]
  /// Shear stiffness S = κ (1 + ε̄) Σ G_i A_i with G_i = E_i / (2 (1 + ν)), the tangent moduli
  /// at ε̄ (docs/variants.md §1.1) [N]. Computed for both theories; only Timoshenko uses it.
  double shear_stiffness_N = 0.0;
  /// Φ = 12 μ_c / (S L²) [-], the size of the shear effect (0 would be Euler–Bernoulli).
  double shear_parameter = 0.0;
};

/// Section quantities for a validated parameter set and load.
SectionProperties compute_section(const BeamParameters& params, const BeamLoad& load);

/// Derivatives, with respect to the load, of the section quantities the beam problem uses
/// (L, μ_c, M_c,0, M̃_r); everything else about the beam is load-free. The coupled model
/// needs them for its Jacobian (∂R_beam/∂ε̄, ∂R_beam/∂θ_G, ∂R_beam/∂a_ta).
struct SectionLoadDerivatives {
  double dL_dstrain_m = 0.0;            ///< dL/dε̄ = L0, eq. (VFElongation) [m]
  double dmu_dstrain_N_m2 = 0.0;        ///< dμ_c/dε̄, eq. (Muc) with E_i(ε̄) [N·m²]
  double dMc0_dstrain_N_m = 0.0;        ///< dM_c,0/dε̄ = Σ (r_c − r_i) A_i E_i, eq. (M0) [N·m]
  double dMc0_da_ta_N_m = 0.0;          ///< dM_c,0/da_ta = (r_c − r_ta) A_ta σ_a,max [N·m]
  double dMr_dtheta_N_m_per_rad = 0.0;  ///< dM̃_r/dθ_G = −K_r, eq. (TildeMr) [N·m/rad]
  double dS_dstrain_N = 0.0;            ///< dS/dε̄ = κ/(2(1+ν)) Σ A_i (E_i + (1+ε̄) E_i') [N]
};

/// The derivatives at `load`, given s = compute_section(params, load).
SectionLoadDerivatives section_load_derivatives(const BeamParameters& params, const BeamLoad& load,
                                                const SectionProperties& s);

/// Independent form of μ_c about the neutral axis: (1+ε̄) Σ E_i (I_i + A_i (r_i − r_n)²).
double bending_stiffness_neutral_axis(const BeamParameters& params, const SectionProperties& s,
                                      double strain);

}  // namespace vfbeam
