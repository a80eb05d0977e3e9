#pragma once
/// \file plausible_strain.hpp
/// The nominal strains a vocal fold reaches: measured elongations of the fold lie between
/// about −30 % (shortening by the TA) and +50 % (stretching by the CT), so a strain far outside
/// is more likely a percentage typed as a fraction than a posture.
#include <string>

namespace vfbeam {

inline constexpr double kPlausibleStrainMin = -0.5;  ///< below this a strain carries a warning [-]
inline constexpr double kPlausibleStrainMax = 0.6;   ///< above this a strain carries a warning [-]

/// The warning for a nominal strain ε̄ outside [kPlausibleStrainMin, kPlausibleStrainMax],
/// naming the elongation in percent; empty inside.
std::string implausible_strain_warning(double strain);

}  // namespace vfbeam
