#pragma once
/// \file profile_glottis.hpp
/// A rest glottis of any shape (phonation model §16): the cover masses translate rigidly and
/// their medial surfaces keep a given rest half-gap profile g(z), piecewise linear on a grid
/// from the anterior commissure (z = 0) to the vocal process (z = L). The lower mass's profile
/// is the upper one plus the TBCM's tiny convergence ξ_c·z/L (phonation model choice 2).
///
/// With shifts s_i = x_i − ḡ_i (ḡ_i the profile's mean, the spring rest), the medial surfaces
/// are w_u = s_u + g(z) and w_l = s_l + g(z) + ξ_c z/L, and every glottal quantity is an exact
/// integral along z, evaluated per linear segment with the segment clipped at its zero crossing:
///   a_i = 2∫max(0, w_i) dz,  α_i = (1/L)∫H(−w_i) dz,  C_i = (1/L)∫_{w_i<0}(w_i + η_col w_i³) dz,
/// so that F_i,col = −h_i·C_i, and a_m = 2∫max(0, min(w_u, w_l)) dz (the pointwise minimum,
/// choice 3), or the TBCM's max(0, min(a_u, a_l)) on request. For a straight g these are the
/// TBCM's closed forms of §3 and §5.4.
#include <vector>

#include "vfbeam/core/phonation/tbcm_geometry.hpp"

namespace vfbeam::phonation {

/// The glottal area rule of the profile model.
enum class AreaRule {
  pointwise_minimum,    ///< a_m = 2∫ max(0, min(w_u, w_l)) dz (phonation model choice 3)
  minimum_of_integrals  ///< a_m = max(0, min(a_u, a_l)), the TBCM's rule (for comparison)
};

struct ProfileGeometry {
  TbcmGeometry geometry;      ///< areas, contact fractions and contact area (§3)
  double collision_u_m = 0;   ///< C_u = (1/L)∫_{w_u<0}(w_u + η_col w_u³) dz [m] (≤ 0)
  double collision_l_m = 0;   ///< C_l, the same for the lower mass [m]
};

class ProfileGlottis {
public:
  /// \param z_m  grid from 0 to L, strictly increasing (≥ 2 points) [m]
  /// \param g_m  rest half-gap at the grid points (< 0 where the folds overlap) [m]
  /// \param xi_c_m the lower mass's extra posterior opening ξ_c [m]
  /// Throws InvalidInput("profile", …) for a grid that is not increasing from 0, sizes that
  /// differ, or non-finite values.
  ProfileGlottis(std::vector<double> z_m, std::vector<double> g_m, double xi_c_m, AreaRule rule = AreaRule::pointwise_minimum);

  double length_m() const { return z_.back(); }
  double mean_upper_m() const { return mean_u_; }  ///< ḡ_u [m]
  double mean_lower_m() const { return mean_l_; }  ///< ḡ_l = ḡ_u + ξ_c/2 [m]
  const std::vector<double>& z_m() const { return z_; }
  const std::vector<double>& g_m() const { return g_; }
  AreaRule area_rule() const { return rule_; }

  /// The glottal quantities at cover positions x_u, x_l [m]; T_u, T_l and L_g of p give the
  /// contact area L_g(T_u α_u + T_l α_l); eta_col [1/m²] the collision cubic.
  ProfileGeometry evaluate(const BodyCoverParameters& p, double x_u_m, double x_l_m, double eta_col_m2) const;

private:
  std::vector<double> z_, g_;
  double xi_c_;
  AreaRule rule_;
  double mean_u_ = 0, mean_l_ = 0;
};

/// A straight profile g(z) = max(0, ξ02)·z/L on n points: the TBCM's upper mass (for checks).
ProfileGlottis straight_profile(const BodyCoverParameters& p, int points = 21, AreaRule rule = AreaRule::pointwise_minimum);

}  // namespace vfbeam::phonation
