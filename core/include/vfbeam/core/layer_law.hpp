#pragma once
/// \file layer_law.hpp
/// Constitutive law of one vocal-fold layer (the paper's exponential law behind
/// eq. (StressField)): nonlinear elastic, symmetric about zero strain, plus a constant
/// active stress for the TA layer.

namespace vfbeam {

struct LayerLaw {
  double m_Pa = 0.0;             ///< stress scale m_i [Pa]
  double n = 0.0;                ///< exponential rate n_i [-]
  double sigma_a_max_Pa = 0.0;   ///< maximum active stress [Pa] (0 for passive layers)

  /// Nonlinear stress σ̄_i(ε, a) = sign(ε) m (exp(|n ε|) − 1) + a σ_a,max  [Pa].
  double stress_Pa(double strain, double activation) const;
  /// Tangent modulus E_i = dσ̄_i/dε = m n exp(|n ε|)  [Pa] (the active term is strain-free).
  double tangent_modulus_Pa(double strain) const;
  /// dE_i/dε = sign(ε) m n² exp(|n ε|)  [Pa] (0 at ε = 0, the mean of the one-sided limits).
  double tangent_modulus_slope_Pa(double strain) const;
};

}  // namespace vfbeam
