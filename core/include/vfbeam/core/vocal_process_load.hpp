#pragma once
/// \file vocal_process_load.hpp
/// An external load on the vocal process — the fold pushing back on the arytenoid under
/// two-way coupling (docs/variants.md §2) — and the generalised forces by which it enters
/// the CAJ balance (docs/posture.md §6.1): Q = Jᵀ F with J = ∂(ξ02, ψ02)/∂(ξ_a, ψ_a, θ_a) from
/// the vocal-process coordinates of docs/posture.md §9.2. Templated on the scalar type, like
/// posture_equations.hpp, so that the solvers differentiate it exactly.
#include <array>
#include <cmath>
#include <cstddef>

#include "vfbeam/core/posture_equations.hpp"
#include "vfbeam/core/posture_parameters.hpp"

namespace vfbeam {

/// The load on the vocal process, constant with respect to the joint state.
struct VocalProcessLoad {
  double fx_N = 0, fy_N = 0;  ///< force on the vocal process in the posture frame (x lateral, y anterior, docs/posture.md §1.1) [N]
  double moment_N_m = 0;      ///< moment on the arytenoid in the θ_a sense (adductory), added to the θ_a equation as is [N·m]

  /// True when every component is zero (the load then adds nothing, not even a rounding).
  bool is_zero() const { return fx_N == 0.0 && fy_N == 0.0 && moment_N_m == 0.0; }
  /// Throws InvalidInput("vocal_process_load.fx_N", …) etc. for a non-finite component.
  void validate() const;
};

namespace posture {

/// J = ∂(ξ02, ψ02)/∂(ξ_a, ψ_a, θ_a) at arytenoid angle θ_a (docs/variants.md §2, from
/// docs/posture.md §9.2): row 0 is ∂ξ02 [1, 0, m/rad], row 1 is ∂ψ02 [0, 1, m/rad].
template <class S>
std::array<std::array<S, 3>, 2> vocal_process_jacobian(const PostureParameters& p, const S& theta_a) {
  using std::cos;
  using std::sin;
  const double c = p.x_caj_m - p.x02_rest_m;
  const S s = sin(theta_a), co = cos(theta_a);
  return {{{S(1.0), S(0.0), c * s + p.y_caj_m * co},
           {S(0.0), S(1.0), p.y_caj_m * s - c * co}}};
}

/// Generalised forces of the load by virtual work, Q = Jᵀ (fx, fy) plus the moment in the third
/// entry: (Q_ξ [N], Q_ψ [N], Q_θ [N·m]), the right-side terms of the ξ_a, ψ_a and θ_a equations.
template <class S>
std::array<S, 3> vocal_process_generalized_forces(const PostureParameters& p, const JointState<S>& q,
                                                  const VocalProcessLoad& load) {
  const auto J = vocal_process_jacobian(p, q.theta_a);
  return {J[0][0] * load.fx_N + J[1][0] * load.fy_N, J[0][1] * load.fx_N + J[1][1] * load.fy_N,
          J[0][2] * load.fx_N + J[1][2] * load.fy_N + load.moment_N_m};
}

/// Adds Q to rows 0, 1, 2 (the ξ_a, ψ_a, θ_a equations) of a joint balance r, static or dynamic.
/// A zero load leaves r untouched, so the unloaded model is bit-identical to the model without
/// a load.
template <class S, std::size_t N>
void add_vocal_process_load(const PostureParameters& p, const JointState<S>& q, const VocalProcessLoad& load,
                            std::array<S, N>& r) {
  static_assert(N >= 3, "the balance has the three CAJ rows first");
  if (load.is_zero()) return;
  const std::array<S, 3> Q = vocal_process_generalized_forces(p, q, load);
  for (std::size_t i = 0; i < 3; ++i) r[i] += Q[i];
}

}  // namespace posture
}  // namespace vfbeam
