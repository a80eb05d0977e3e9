#include "vfbeam/core/plausible_strain.hpp"

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam {

std::string implausible_strain_warning(double strain) {
  if (strain >= kPlausibleStrainMin && strain <= kPlausibleStrainMax) return {};
  return "the nominal strain " + format_value(strain) + " (an elongation of " + format_value(100.0 * strain) +
         " %) lies outside the [" + format_value(kPlausibleStrainMin) + ", " + format_value(kPlausibleStrainMax) +
         "] a vocal fold reaches: a strain is a fraction (0.05 is 5 %), not a percentage";
}

}  // namespace vfbeam
