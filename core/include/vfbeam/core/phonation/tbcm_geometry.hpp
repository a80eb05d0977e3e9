#pragma once
/// \file tbcm_geometry.hpp
/// The triangular glottis of the TBCM (docs/phonation.md §3): straight medial profiles
/// w_i(z) = x_i − Δ_i/2 + Δ_i·z/L_g from the anterior commissure (z = 0) to the vocal process,
/// their contact fractions, open areas (two symmetric folds) and the contact area.
#include "vfbeam/core/phonation/body_cover_parameters.hpp"
#include "vfbeam/core/phonation/tbcm_state.hpp"

namespace vfbeam::phonation {

struct TbcmGeometry {
  double delta_u_m = 0, delta_l_m = 0;  ///< effective posterior openings Δ_u, Δ_l [m]
  double alpha_u = 0, alpha_l = 0;      ///< contact fractions α_i ∈ [0, 1] [-]
  double a_u_m2 = 0, a_l_m2 = 0;        ///< open areas of the two portions [m²]
  double a_m_m2 = 0;                    ///< membranous glottal area max(0, min(a_u, a_l)) [m²]
  double contact_area_m2 = 0;           ///< one side's contact area L_g(T_u α_u + T_l α_l) [m²]
};

/// Δ_u = max(0, ξ02), Δ_l = max(ξ01 − ξ02, ξ01) (docs/phonation.md §3).
double tbcm_delta_upper(const BodyCoverParameters& p);
double tbcm_delta_lower(const BodyCoverParameters& p);

/// α = clamp((D/2 − x)/D, 0, 1) for an opening D > 0; for D = 0, 1 when x ≤ 0 else 0 (§3).
double tbcm_contact_fraction(double x_m, double opening_m);

/// The geometry at cover positions x_u, x_l (§3). The lower mass's α uses max(0, ξ01) with
/// reference_compatible (§17 item 2), Δ_l otherwise.
TbcmGeometry tbcm_geometry(const BodyCoverParameters& p, double x_u_m, double x_l_m, const TbcmVariant& v);

}  // namespace vfbeam::phonation
