#include "vfbeam/core/beam_parameters.hpp"

#include <cmath>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam {

const char* layer_name(Layer layer) {
  switch (layer) {
    case Layer::muc: return "muc";
    case Layer::lig: return "lig";
    case Layer::ta: return "ta";
  }
  return "?";
}

const char* to_string(BeamTheory theory) {
  return theory == BeamTheory::timoshenko ? "timoshenko" : "euler-bernoulli";
}

BeamTheory beam_theory_from_string(const std::string& field, const std::string& name) {
  if (name == "euler-bernoulli") return BeamTheory::euler_bernoulli;
  if (name == "timoshenko") return BeamTheory::timoshenko;
  throw InvalidInput(field, "'" + name + "'", "euler-bernoulli | timoshenko");
}

void BeamParameters::validate() const {
  require_greater("L0_m", L0_m, 0.0);
  require_greater("b_m", b_m, 0.0);
  require_in_closed("theta0_rad", theta0_rad, -1.5, 1.5);
  require_greater("K_col_N_per_m2", K_col_N_per_m2, 0.0);
  require_in_closed("K_r_N_m_per_rad", K_r_N_m_per_rad, 0.0, INFINITY);
  require_in_closed("foundation_N_per_m2", foundation_N_per_m2, 0.0, kMaxFoundation_N_per_m2);
  require_in_closed("K_p_N_m_per_rad", K_p_N_m_per_rad, 0.0, kMaxPosteriorSpring_N_m_per_rad);
  require_in_closed("poisson", poisson, 0.0, 0.4999);
  require_in_closed("shear_correction", shear_correction, 1e-3, 1.0);
  if (!std::isfinite(K_r_N_m_per_rad))
    throw InvalidInput("K_r_N_m_per_rad", format_value(K_r_N_m_per_rad), "[0, inf)");
  for (Layer l : kLayers) {
    const std::string prefix = std::string("layers.") + layer_name(l) + ".";
    const LayerParameters& p = layer(l);
    require_greater(prefix + "area_m2", p.area_m2, 0.0);
    require_greater(prefix + "m_Pa", p.law.m_Pa, 0.0);
    require_greater(prefix + "n", p.law.n, 0.0);
    require_in_closed(prefix + "sigma_a_max_Pa", p.law.sigma_a_max_Pa, 0.0, 1e9);
  }
}

}  // namespace vfbeam
