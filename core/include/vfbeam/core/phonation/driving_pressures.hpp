#pragma once
/// \file driving_pressures.hpp
/// The intraglottal pressures on the two cover masses (docs/phonation.md §5.5): Titze (2002)
/// in the open phase, the contact rules with zero hydrostatic pressure when closed.
#include "vfbeam/core/phonation/tbcm_geometry.hpp"

namespace vfbeam::phonation {

struct DrivingPressures {
  double P_u_Pa = 0, P_l_Pa = 0;  ///< mean pressures on the upper and lower mass [Pa]
};

/// Pressures from the geometry g, the total pressures P_s (subglottal) and P_e (supraglottal)
/// of the previous sample, and the first vocal-tract area A_e [m²] (docs/phonation.md §5.5).
/// With a_u = a_l the detachment height is 0 under reference_compatible (MATLAB's
/// max(0, NaN), §17 item 3) and T (its limit from the divergent side) otherwise; the
/// convergent branch a_l ≥ a_u is taken there, so both give the same pressures.
DrivingPressures driving_pressures(const BodyCoverParameters& p, const TbcmGeometry& g, double P_s_Pa,
                                   double P_e_Pa, double A_e_m2, const TbcmConstants& k, const TbcmVariant& v);

}  // namespace vfbeam::phonation
