#pragma once
/// \file posture_static_solver.hpp
/// Static equilibrium of the posture model: Newton on the five joint balances with the Kelvin
/// stresses at their steady values, an exact Jacobian by forward-mode automatic
/// differentiation, a backtracking line search on the scaled residual norm and a
/// Levenberg–Marquardt safeguard.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vfbeam/core/posture_model.hpp"
#include "vfbeam/solvers/base/solver_status.hpp"

namespace vfbeam {

/// Halvings of the line search from which an accepted step counts as stalled
/// (PostureStaticOptions::max_stalled_steps).
constexpr int kStallHalvings = 12;

struct PostureStaticOptions {
  double force_tol_N = 1e-11;     ///< stop when the scaled residual (all rows as forces) ≤ this [N]
  int max_iterations = 100;
  int max_line_search_steps = 30;
  /// Stalled steps after which the solve stops with line_search_failed; negative: no limit
  /// but the damping's own (10⁶). A step stalls when its line search fails (the
  /// Levenberg–Marquardt damping then rises tenfold) or accepts less than 2⁻¹² of the step
  /// (kStallHalvings halvings). A caller that can refuse a point (an optimiser's trial step) sets
  /// a small budget: near the vocal processes' collision switch, where the balance has no exact
  /// root, a solve otherwise spends about 800 residual evaluations on such steps before it gives up.
  int max_stalled_steps = -1;
  double max_step_rad = 0.2;      ///< largest change of θ_a in one step [rad]
  double max_step_m = 2e-3;       ///< largest change of ξ_a, ψ_a in one step [m]
  double max_step_strain = 0.1;   ///< largest change of ε_t, ε_r in one step [-]
  void validate() const;
};

struct PostureStaticResult {
  SolverStatus status = SolverStatus::max_iterations;
  std::string message;
  int iterations = 0;
  int residual_evaluations = 0;
  int relaxations = 0;            ///< odeint relaxations run on the way (solve_posture_equilibrium's fallback)
  double residual_norm_N = 0.0;   ///< scaled ‖r‖∞ [N]
  JointState<double> q{};
  PostureOutputs outputs;
  double seconds = 0.0;
  /// Sentences on how the result was reached when that matters to the user (e.g. the slower
  /// relaxation path of solve_posture_equilibrium); empty when none.
  std::vector<std::string> warnings;
};

/// Scaling of the residual rows to forces: (1, 1, 1/R_CAJ, 1/h, 1).
Eigen::Matrix<double, 5, 1> posture_residual_scale(const PostureParameters& p);

/// The scaled residual ‖D r(q)‖∞ of the joint balance at q [N], the norm every posture method
/// reports.
double posture_residual_norm(const PostureModel& model, const JointState<double>& q, const Activations& a);

/// Residual and its exact Jacobian at q (the Jacobian is d r / d q with q ordered as in
/// JointState).
void posture_residual_jacobian(const PostureModel& model, const JointState<double>& q,
                               const Activations& a, Eigen::Matrix<double, 5, 1>& r,
                               Eigen::Matrix<double, 5, 5>& J);

/// Gradients in q of what drives the beam: ε̄ = ε_VF and θ_G (docs/posture.md §9.1, §9.3), exact (by
/// automatic differentiation of the same templates the outputs use).
void posture_drive_gradients(const PostureModel& model, const JointState<double>& q,
                             Eigen::Matrix<double, 1, 5>& d_strain, Eigen::Matrix<double, 1, 5>& d_theta_g);

/// Solve from q0 (the all-zero joint state when omitted).
PostureStaticResult solve_posture_static(const PostureModel& model, const Activations& a,
                                         const PostureStaticOptions& options = {},
                                         const JointState<double>* q0 = nullptr);

/// The static solve with its safeguard: Newton from rest, and when that fails, the odeint
/// relaxation (defaults) polished by Newton from the relaxed state. The fallback is reported
/// in the message.
PostureStaticResult solve_posture_equilibrium(const PostureModel& model, const Activations& a,
                                              const PostureStaticOptions& options = {},
                                              const JointState<double>* q0 = nullptr);

}  // namespace vfbeam
