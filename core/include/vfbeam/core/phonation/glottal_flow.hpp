#pragma once
/// \file glottal_flow.hpp
/// The interactive quasi-steady glottal flow with a viscous slit term, the reference's
/// 'LUCERO2015' law (docs/phonation.md §7).
namespace vfbeam::phonation {

struct GlottalFlowConstants {
  double mu_Pa_s = 18.36922e-6;     ///< air viscosity μ [Pa·s]
  double rho_kg_m3 = 1.146;         ///< air density ρ [kg/m³]
  double c_m_s = 350.0;             ///< speed of sound c [m/s]
  /// Length of the viscous slit L_f = L0_posture + |Ψ_PGO| = 17.3 + 2.5 mm, a constant in the
  /// reference (§2 step 5, §17 item 5, a modelling choice kept) [m].
  double viscous_length_m = 19.8e-3;
};

/// U_g = 2A_g³Δp / (B + √(B² + 2k_t·ρ·A_g⁴·|Δp|)) [m³/s], the root of
/// (k_tρ/2A_g²)·U|U| + (γ/A_g³ + ρc/A*)·U = Δp with Δp = 2P_s⁺ − 2P_e⁻ (r_s = r_e = 1, §17
/// item 4), k_t = (1 − A_g/A_e)² + (A_g/A_e)², γ = 12μL_f²T_g, B = ρc·A_g³/A* + γ and
/// A* = (1/A_e + 1/A_s)⁻¹ (docs/phonation.md §7). Zero for A_g ≤ 0.
/// \param A_g_m2 glottal area a_m + A_PGO [m²]; \param T_g_m fold thickness [m]
/// \param P_s_plus_Pa, P_e_minus_Pa the incident waves at the glottis [Pa]
/// \param A_s_m2, A_e_m2 the first subglottal and supraglottal areas [m²]
double glottal_flow(double A_g_m2, double T_g_m, double P_s_plus_Pa, double P_e_minus_Pa, double A_s_m2,
                    double A_e_m2, const GlottalFlowConstants& k = {});

}  // namespace vfbeam::phonation
