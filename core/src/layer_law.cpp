#include "vfbeam/core/layer_law.hpp"

#include <cmath>

namespace vfbeam {

double LayerLaw::stress_Pa(double strain, double activation) const {
  const double passive = std::copysign(m_Pa * std::expm1(std::abs(n * strain)), strain);
  return (strain == 0.0 ? 0.0 : passive) + activation * sigma_a_max_Pa;
}

double LayerLaw::tangent_modulus_Pa(double strain) const {
  return m_Pa * n * std::exp(std::abs(n * strain));
}

double LayerLaw::tangent_modulus_slope_Pa(double strain) const {
  if (strain == 0.0) return 0.0;
  return std::copysign(m_Pa * n * n * std::exp(std::abs(n * strain)), strain);
}

}  // namespace vfbeam
