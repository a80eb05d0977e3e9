#pragma once
/// \file tbcm_state.hpp
/// The state and the fixed constants of one fold of the triangular body-cover model
/// (docs/phonation.md §3, §5). x is the medial–lateral coordinate from the glottal midline,
/// positive = lateral = open; the cover positions are the means of their medial profiles.

namespace vfbeam::phonation {

struct TbcmState {
  double x_u_m = 0, x_l_m = 0, x_b_m = 0;        ///< upper, lower cover and body positions [m]
  double v_u_m_s = 0, v_l_m_s = 0, v_b_m_s = 0;  ///< their velocities [m/s]
};

/// The model's fixed constants (docs/phonation.md §5; the reference's values).
struct TbcmConstants {
  double x_b0_m = 3e-3;             ///< body rest position [m]
  double eta_m2 = 1e6;              ///< spring nonlinearity η = η_u = η_l = η_b [1/m²]
  double eta_col_m2 = 5e6;          ///< collision-spring nonlinearity η_col [1/m²]
  double collision_factor = 3.0;    ///< h_i = collision_factor·k_i [-]
  double zeta_u = 0.6, zeta_l = 0.1, zeta_b = 0.15;  ///< open-phase damping ratios [-]
  double zeta_contact = 1.0;        ///< added to ζ_u, ζ_l in proportion to α [-]
  double separation_ratio = 1.05;   ///< s_pr of the Titze (2002) detachment area [-]
  double min_spring_rest_m = -1e-4; ///< reference only: r_u = ½·max(this, ξ02) [m] (§5.1)
};

/// Which details of the reference are reproduced (docs/phonation.md §17). `reference_compatible`
/// restores items 1–3 (the lower collision cubic with the upper depth range, the mismatched
/// rest offsets, the 0/0 detachment height read as 0); otherwise they are mended.
struct TbcmVariant {
  bool reference_compatible = false;
};

}  // namespace vfbeam::phonation
