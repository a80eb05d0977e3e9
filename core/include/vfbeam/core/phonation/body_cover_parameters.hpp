#pragma once
/// \file body_cover_parameters.hpp
/// The body-cover parameters of the triangular body-cover model (TBCM) from a posture: the
/// Titze & Story (2002) rules as updated by Alzamendi (docs/posture.md §10; docs/phonation.md §4),
/// and the TBCM repository's posterior glottal opening (docs/phonation.md §3).
#include "vfbeam/core/posture_model.hpp"

namespace vfbeam::phonation {

/// The rest dimensions of the body-cover fold (docs/posture.md §10 table).
struct BodyCoverDimensions {
  double length_m = 16e-3;      ///< L0 of the body-cover model (not the posture's 17.3 mm)
  double thickness_m = 3e-3;    ///< T0
  double mucosa_depth_m = 2e-3;    ///< D_muc0
  double ligament_depth_m = 2e-3;  ///< D_lig0
  double muscle_depth_m = 4e-3;    ///< D_mus0
  static BodyCoverDimensions male() { return {}; }
  static BodyCoverDimensions female() { return {10e-3, 2e-3, 1.5e-3, 1.5e-3, 3e-3}; }
};

/// The parameters of one fold of the TBCM that the posture sets (docs/phonation.md §4). These
/// are the columns of the reference trace (`Lg, Tg, Tu, Tl, xi_01, xi_02, ku, kl, kc, kb, mu,
/// ml, mb, a_PGO`).
struct BodyCoverParameters {
  double L_g_m = 0;     ///< fold length L_g [m]
  double T_g_m = 0;     ///< fold thickness T_g [m]
  double T_u_m = 0;     ///< upper cover mass thickness T_u [m]
  double T_l_m = 0;     ///< lower cover mass thickness T_l = Z [m]
  double xi01_m = 0;    ///< lower-mass posterior half-width ξ01 = ξ02 + ξ_c [m]
  double xi02_m = 0;    ///< vocal-process half-width ξ02 [m]
  double k_u_N_m = 0, k_l_N_m = 0, k_c_N_m = 0, k_b_N_m = 0;  ///< springs [N/m]
  double m_u_kg = 0, m_l_kg = 0, m_b_kg = 0;                   ///< masses [kg]
  double pgo_area_m2 = 0;  ///< posterior (cartilaginous) glottal opening A_PGO [m²]
  double strain = 0;       ///< ε_VF [-] (informative; not used by the fold dynamics)
  double sigma_body_Pa = 0, sigma_cover_Pa = 0;  ///< layer stresses σ_b, σ_c [Pa]
};

/// The TBCM repository's posterior wall (docs/phonation.md §3): Ξ = 3.2 mm, Ψ = −2.5 mm, and the
/// clamp Ξ' = max(0, Ξ + ξ_a). (The posture model's own getter uses 3.0 mm, −2.0 mm and no clamp,
/// docs/posture.md §9.4.)
struct PgoWall {
  double xi_m = 3.2e-3;
  double psi_m = -2.5e-3;
};

/// A_PGO = max(0, (ξ02 + Ξ')·(ψ02 − Ψ)), Ξ' = max(0, Ξ + ξ_a) (docs/phonation.md §3) [m²].
double tbcm_pgo_area(const PostureOutputs& o, const PgoWall& wall = {});

/// The rules of docs/posture.md §10 at posture state y (whose Kelvin stresses σ_y of the TA,
/// ligament and mucosa enter the layer stresses) with TA activation a_ta ∈ [0, 1], and the
/// TBCM PGO. Throws InvalidInput("a_ta", …) outside [0, 1].
BodyCoverParameters body_cover_parameters(const PostureModel& model, const PostureState& y, double a_ta,
                                          const BodyCoverDimensions& dims = {}, const PgoWall& wall = {});

}  // namespace vfbeam::phonation
