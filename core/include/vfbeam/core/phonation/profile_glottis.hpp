#pragma once
/// \file profile_glottis.hpp
/// A rest glottis of any shape (docs/phonation.md §16): the cover masses translate rigidly and
/// their medial surfaces keep a given rest half-gap profile g(z), piecewise linear on a grid
/// from the anterior commissure (z = 0) to the vocal process (z = L). The lower mass's profile
/// is the upper one plus the TBCM's tiny convergence ξ_c·z/L (docs/phonation.md §1 choice 2).
///
/// With shifts s_i = x_i − ḡ_i (ḡ_i the profile's mean, the spring rest), the medial surfaces
/// are w_u = s_u + g(z) and w_l = s_l + g(z) + ξ_c z/L, and every glottal quantity is an exact
/// integral along z, evaluated per linear segment with the segment clipped at its zero crossing:
///   a_i = 2∫max(0, w_i) dz,  α_i = (1/L)∫H(−w_i) dz,  C_i = (1/L)∫_{w_i<0}(w_i + η_col w_i³) dz,
/// so that F_i,col = −h_i·C_i, and a_m = 2∫max(0, min(w_u, w_l)) dz (the pointwise minimum,
/// choice 3), or the TBCM's max(0, min(a_u, a_l)) on request. For a straight g these are the
/// TBCM's closed forms of §3 and §5.4.
///
/// Cost (§16, note on cost): with the profile fixed, a_i, α_i and C_i depend on the one shift
/// s_i: on each interval between the sorted nodal values −g_k they are polynomials in s of
/// degree 2, 1 and 4 (which segments are open, closed or crossing does not change inside it).
/// The constructor tabulates them: per interval, the exact values at 5 interior Chebyshev
/// points (first kind: at an interval's end a flat segment makes the contact length jump), so
/// that barycentric interpolation reproduces the polynomials to rounding; a sample is then a
/// binary search and an O(1) evaluation per mass. The pointwise-minimum area needs the O(N)
/// sweep only while the two profiles cross inside the fold (0 < s_u − s_l < ξ_c, a band of
/// ξ_c ≈ 0.3 µm); elsewhere one profile lies inside the other and a_m = min(a_u, a_l) exactly.
#include <array>
#include <vector>

#include "vfbeam/core/phonation/tbcm_geometry.hpp"

namespace vfbeam::phonation {

/// The glottal area rule of the profile model.
enum class AreaRule {
  pointwise_minimum,    ///< a_m = 2∫ max(0, min(w_u, w_l)) dz (docs/phonation.md §1 choice 3)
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
  /// `tabulate` false skips the shift tables (every evaluation is the O(N) sweep): for a
  /// profile that changes every few samples, where building the tables would cost more.
  ProfileGlottis(std::vector<double> z_m, std::vector<double> g_m, double xi_c_m,
                 AreaRule rule = AreaRule::pointwise_minimum, double eta_col_m2 = 5e6, bool tabulate = true);

  double length_m() const { return z_.back(); }
  double mean_upper_m() const { return mean_u_; }  ///< ḡ_u [m]
  double mean_lower_m() const { return mean_l_; }  ///< ḡ_l = ḡ_u + ξ_c/2 [m]
  const std::vector<double>& z_m() const { return z_; }
  const std::vector<double>& g_m() const { return g_; }
  AreaRule area_rule() const { return rule_; }

  /// The glottal quantities at cover positions x_u, x_l [m]; T_u, T_l and L_g of p give the
  /// contact area L_g(T_u α_u + T_l α_l); eta_col [1/m²] the collision cubic.
  /// Tabulated (O(log N)) when the tables exist and eta_col_m2 is the one they were built for
  /// (the constructor's), the exact O(N) sweep otherwise.
  ProfileGeometry evaluate(const BodyCoverParameters& p, double x_u_m, double x_l_m, double eta_col_m2) const;
  /// The same by the O(N) sweep over all segments (the reference for the tables).
  ProfileGeometry evaluate_exact(const BodyCoverParameters& p, double x_u_m, double x_l_m, double eta_col_m2) const;

  /// The tables' collision nonlinearity (the TBCM's η_col = 5e6 1/m² unless given) [1/m²].
  double table_eta_col_m2() const { return eta_; }

  /// One mass's integrals of the shift s as a piecewise polynomial (see the file comment).
  class ShiftTable {
  public:
    ShiftTable() = default;
    ShiftTable(const std::vector<double>& z, const std::vector<double>& g, double eta);
    /// ∫max(0, s + g) dz [m²], ∫H(−(s + g)) dz [m], ∫_{s+g<0}(w + ηw³) dz [m²].
    void evaluate(double s, double& positive, double& contact, double& spring) const;

  private:
    struct Interval {
      double mid = 0, half = 1;                           ///< s = mid + half·t, t ∈ [−1, 1]
      std::array<double, 5> positive{}, contact{}, spring{};  ///< values at the Chebyshev points
    };
    std::vector<double> breaks_;       ///< sorted distinct −g_k
    std::vector<Interval> intervals_;  ///< breaks_.size() + 1 (two unbounded ends)
  };

private:
  struct MassIntegrals {
    double positive = 0, contact = 0, spring = 0;  ///< ∫max(0, w) [m²], ∫H(−w) [m], ∫_{w<0}(w + ηw³) [m²]
  };
  ProfileGeometry assemble(const BodyCoverParameters& p, double s_u, double s_l, const MassIntegrals& u,
                           const MassIntegrals& l, bool sweep_minimum) const;

  std::vector<double> z_, g_, g_lower_;
  double xi_c_;
  AreaRule rule_;
  double mean_u_ = 0, mean_l_ = 0;
  double eta_ = 5e6;
  bool tabulated_ = true;
  ShiftTable upper_, lower_;
  double pointwise_min_area(double s_u, double s_l) const;
};

/// A straight profile g(z) = max(0, ξ02)·z/L on n points: the TBCM's upper mass (for checks).
ProfileGlottis straight_profile(const BodyCoverParameters& p, int points = 21, AreaRule rule = AreaRule::pointwise_minimum);

}  // namespace vfbeam::phonation
