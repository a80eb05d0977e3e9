#pragma once
/// \file identifiability.hpp
/// How well an observation determines the activations near a solution of the inverse problem:
/// the singular value decomposition of the weighted sensitivity matrix S = ∂r/∂a (r the
/// residuals divided by their standard deviations), read as the linearised Gaussian posterior
/// of the activations. A combination v·a along a right singular vector v (unit length) has the
/// standard deviation 1/σ_v.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vfbeam/core/muscle.hpp"

namespace vfbeam {

/// The 95 % two-sided normal quantile.
inline constexpr double kNormalQuantile95 = 1.959963984540054;

/// How well the data determine a combination of activations, by its 95 % half-width h.
enum class Determination {
  well_determined,    ///< h ≤ 0.1
  determined,         ///< h ≤ 0.5
  poorly_determined,  ///< h ≤ 1
  not_determined,     ///< h > 1 (or σ = 0)
};
/// "well determined", "determined", "poorly determined", "not determined" (the JSON's words).
const char* to_string(Determination d);
/// The determination of a half-width [-].
Determination determination_of(double half_width);

struct ActivationDirection {
  PerMuscle<double> weights{};  ///< unit vector over (lca, ia, pca, ct, ta); 0 for muscles not fitted
  double singular_value = 0;        ///< σ [1 per unit activation]
  double half_width = 0;            ///< 95 % half-width of the combination, kNormalQuantile95/σ [-] (inf for σ = 0)
  std::string combination;          ///< in words, e.g. "a_lca + 0.98 a_ia - 0.21 a_ta"
  Determination determination = Determination::not_determined;
};

struct Identifiability {
  std::vector<ActivationDirection> directions;  ///< best determined first
  std::string summary;                          ///< e.g. "only a_lca + a_ia is determined"
  /// The singular values, in the order of directions.
  std::vector<double> singular_values() const;
};

/// Decompose S (rows: weighted residuals; columns: the muscles listed in `muscles`, in that
/// order: GlottisMisfit::free_muscles()).
Identifiability analyse_identifiability(const Eigen::MatrixXd& S, const std::vector<Muscle>& muscles);
/// Deprecated: the muscles by index (0 lca … 4 ta); use the overload of Muscle.
[[deprecated("use analyse_identifiability(S, const std::vector<Muscle>&)")]]
inline Identifiability analyse_identifiability(const Eigen::MatrixXd& S, const std::vector<int>& muscles) {
  return analyse_identifiability(S, muscles_at(muscles));
}

/// The linearised covariance (SᵀS)⁻¹ of the activations in `muscles`' order, with +inf on the
/// diagonal (and NaN off it) for a muscle that enters a direction with σ ≤ 1e-12 σ_max.
Eigen::MatrixXd linearised_covariance(const Eigen::MatrixXd& S);

/// The covariance on the determined directions only, (SᵀS)⁺ = Σ_{σ > c σ_max} v vᵀ/σ² with c the
/// relative cutoff: the right one for a quantity the undetermined directions do not change (its
/// gradient is orthogonal to them, as the fitted half-gap's is). A cutoff above the rounding
/// of S (rows differenced along the state tangent carry ~1e-8 of it) keeps a direction that is
/// undetermined but for that rounding out.
Eigen::MatrixXd determined_covariance(const Eigen::MatrixXd& S, double relative_cutoff = 1e-12);

}  // namespace vfbeam
