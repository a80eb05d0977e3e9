#pragma once
/// \file tbcm_forces.hpp
/// The forces on the three masses of one fold and their accelerations (docs/phonation.md §5):
/// cubic springs, contact-dependent damping, the length-averaged cubic collision spring and
/// the aerodynamic forces. Positive = lateral; forces in N, accelerations in m/s².
#include "vfbeam/core/phonation/driving_pressures.hpp"

namespace vfbeam::phonation {

struct TbcmForces {
  double acc_u_m_s2 = 0, acc_l_m_s2 = 0, acc_b_m_s2 = 0;  ///< accelerations (§5.3)
  double F_u_col_N = 0, F_l_col_N = 0;                    ///< collision forces (§5.4), ≥ 0 (lateral)
};

/// The spring rest positions (§5.1): r_u = ½·max(−0.1 mm, ξ02), r_l = ½Δ_l, in both variants:
/// where the vocal processes cross (ξ02 < 0) the upper mass rests pressed past the midline by
/// up to 0.05 mm, the model's medial compression (§17 item 2: the area offsets stay ½Δ_u).
double tbcm_spring_rest_upper(const BodyCoverParameters& p, const TbcmConstants& k, const TbcmVariant& v);
double tbcm_spring_rest_lower(const BodyCoverParameters& p);

/// F_i,col = −h_i·α_i·[c_i + η_col·c_i·(c_i² + ρ_i²)], c_i = x_i − Δ_i/2 + α_iΔ_i/2, ρ_i = α_iΔ_i/2,
/// h_i = 3k_i: −(h_i/L)∫ over the contact segment of (w + η_col w³) dz (§5.4). Under
/// reference_compatible the lower mass's cubic uses the upper ρ_u (§17 item 1).
void tbcm_collision_forces(const BodyCoverParameters& p, const TbcmState& s, const TbcmGeometry& g,
                           const TbcmConstants& k, const TbcmVariant& v, double& F_u_col, double& F_l_col);

/// All forces at state s with pressures d, and the equations of motion (§5.3):
///   m_u a_u = F_ku + F_du − F_kc + F_eu + F_u,col,  m_l a_l = F_kl + F_dl + F_kc + F_el + F_l,col,
///   m_b a_b = F_kb + F_db − (F_ku + F_du + F_kl + F_dl), with F_ei = (1 − α_i)·L_g·T_i·P_i.
TbcmForces tbcm_forces(const BodyCoverParameters& p, const TbcmState& s, const TbcmGeometry& g,
                       const DrivingPressures& d, const TbcmConstants& k, const TbcmVariant& v);

/// The same equations of motion with the spring rests r_u, r_l [m] and the collision forces
/// F_u,col, F_l,col [N] given (the profile glottis of §16: rests at the profiles' means).
TbcmForces tbcm_forces(const BodyCoverParameters& p, const TbcmState& s, const TbcmGeometry& g,
                       const DrivingPressures& d, const TbcmConstants& k, double rest_u_m, double rest_l_m,
                       double F_u_col_N, double F_l_col_N);

}  // namespace vfbeam::phonation
