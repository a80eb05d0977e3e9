#pragma once
/// \file posture_model.hpp
/// The posture model as one object: parameters and options, the static residual, the
/// continuous-time dynamics and the outputs of docs/posture.md §9.
#include <array>
#include <string>

#include <Eigen/Core>

#include "vfbeam/core/posture_equations.hpp"
#include "vfbeam/core/posture_parameters.hpp"
#include "vfbeam/core/vocal_process_load.hpp"

namespace vfbeam {

/// Outputs of one posture state (docs/posture.md §9), SI units and radians.
struct PostureOutputs {
  double strain = 0, strain_t = 0, strain_r = 0, strain_a = 0;  ///< ε_VF and its parts [-]
  double theta_g = 0;            ///< θ_G = atan(ξ02 / (Lg0 (1 + ε_VF))), the beam's half-angle [rad]
  double xi02 = 0, psi02 = 0;    ///< vocal-process coordinates [m]
  double theta_a = 0, xi_a = 0, psi_a = 0;  ///< arytenoid rotation [rad] and CAJ translation [m]
  double glottic_angle_deg = 0;  ///< full glottic angle 2 atan(ξ02/Lg) [deg]
  double pgo_area = 0;           ///< posterior glottal opening area [m²] (docs/posture.md §9.4)
  double length = 0;             ///< fold length Lg0 (1 + ε_VF) [m]
  double strain_ct = 0;          ///< CT strain [-]
};

/// Continuous-time state of the dynamics (docs/posture.md §1.2 without the stored accelerations):
/// [ξ_a, ξ̇_a, ψ_a, ψ̇_a, θ_a, θ̇_a, ε_t, ε̇_t, ε_r, ε̇_r, σ_y,1..7, σ_i,1..7].
inline constexpr int kPostureStateSize = 24;
using PostureState = Eigen::Matrix<double, kPostureStateSize, 1>;

/// Named positions in PostureState: y[PostureStateIndex::theta_a] is θ_a [rad],
/// y[PostureStateIndex::sigma_y + m] the Kelvin stress σ_y of tissue m [Pa].
struct PostureStateIndex {
  static constexpr int xi_a = 0, xi_a_dot = 1;        ///< CAJ translation ξ_a [m], [m/s]
  static constexpr int psi_a = 2, psi_a_dot = 3;      ///< CAJ translation ψ_a [m], [m/s]
  static constexpr int theta_a = 4, theta_a_dot = 5;  ///< arytenoid rotation θ_a [rad], [rad/s]
  static constexpr int eps_t = 6, eps_t_dot = 7;      ///< CTJ translational strain [-], [1/s]
  static constexpr int eps_r = 8, eps_r_dot = 9;      ///< CTJ rotational strain [-], [1/s]
  static constexpr int sigma_y = 10;                  ///< first of the 7 stresses σ_y,m [Pa]
  static constexpr int sigma_i = 17;                  ///< first of the 7 stresses σ_i,m [Pa]
};

class PostureModel {
public:
  PostureModel(PostureParameters params, PostureModelOptions options = {});

  const PostureParameters& params() const { return params_; }
  const PostureModelOptions& options() const { return options_; }

  /// The external load on the vocal process (docs/variants.md §2), zero unless set. Its
  /// generalised forces Q (vocal_process_load.hpp) enter the ξ_a, ψ_a and θ_a rows of
  /// static_residual and of dynamics, and so every solver built on them. Throws InvalidInput
  /// ("vocal_process_load.fx_N", …) for a non-finite component.
  void set_vocal_process_load(const VocalProcessLoad& load);
  const VocalProcessLoad& vocal_process_load() const { return load_; }

  /// Static residual of the joint balance at q with steady Kelvin stresses (docs/posture.md §6 at rest),
  /// plus the vocal-process load. S = double, or a forward-mode AD scalar for the solvers'
  /// exact Jacobian (the load is constant in q; its Q depends on θ_a).
  template <class S>
  std::array<S, 5> static_residual(const JointState<S>& q, const Activations& a) const {
    std::array<S, 5> r = posture::static_residual(params_, q, a, options_);
    posture::add_vocal_process_load(params_, q, load_, r);
    return r;
  }
  /// Right side of the ODE: dy/dt for state y and activations a. The Kelvin stresses relax with
  /// zero strain rate (docs/posture.md §3.2), the joints are driven by F_m = A_m σ_y,m and the vocal-process
  /// load, with constant damping and the rotational damping switch of §7.3.
  void dynamics(const PostureState& y, const Activations& a, PostureState& dydt) const;
  /// Outputs of docs/posture.md §9 at joint state q.
  PostureOutputs outputs(const JointState<double>& q) const;

  static JointState<double> joints_of(const PostureState& y);
  /// The state whose joints are q, at rest, with the steady Kelvin stresses for activations a.
  PostureState steady_state_of(const JointState<double>& q, const Activations& a) const;

private:
  PostureParameters params_;
  PostureModelOptions options_;
  VocalProcessLoad load_{};
};

}  // namespace vfbeam
