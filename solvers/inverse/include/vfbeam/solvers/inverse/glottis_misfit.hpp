#pragma once
/// \file glottis_misfit.hpp
/// The inverse problem's residuals and their exact sensitivities. For the free activations p
/// (the others fixed), the weighted residuals are
///   profile   r_i = (x2_model(x1_i) − x2_i) / noise      (GlottalFrame::half_gaps_at),
///   features  r   = (model − observed) / sigma           (posterior_gap, max_gap, gap_area,
///                                                         glottic_angle_deg, fold_length),
///   whole     r   = (x1 of the fold's end − largest observed x1) / noise (ObservationExtent::whole),
///   pattern   r   = max(0, violation of each rule) / sigma (five rows; see pattern_penalties),
///   priors    r   = (a_k − mean_k) / sigma_k.
/// Sensitivities by the implicit-function theorem: the coupled state x solves F(x, a) = 0, so
/// dx/da_k = −J⁻¹ ∂F/∂a_k, one back-solve per free activation with the factorised coupled
/// Jacobian of the continuation (CoupledProblem::linearize). The profile rows are then exact
/// (the state gradient of the half-gap at fixed x1 times dx/da_k); the feature rows (maxima,
/// the gap area, the pattern rules) are differenced centrally along the exact state tangent,
/// x ± h dx/da_k with h = 1e-6, which post-processes twice per activation and solves nothing.
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "vfbeam/core/pattern_indicators.hpp"
#include "vfbeam/solvers/coupled/coupled_problem.hpp"
#include "vfbeam/solvers/coupled/glottal_frame.hpp"
#include "vfbeam/solvers/inverse/glottis_observation.hpp"

namespace vfbeam {

/// A Gaussian prior on one activation [-].
struct ActivationPrior {
  double mean = 0.5;
  double sigma = 0.2;
};

/// Which activations are fitted, where the others are held, and the priors.
struct FitParameters {
  PerMuscle<bool> free{true, true, true, true, true};  ///< per muscle (lca, ia, pca, ct, ta)
  Activations fixed;  ///< the values of the muscles that are not free [-]
  PerMuscle<std::optional<ActivationPrior>> priors;  ///< used for free muscles only
  /// The free muscles in model order: the order of the fitted parameters p.
  std::vector<Muscle> free_muscles() const;
  /// Throws InvalidInput: "free" when no muscle is free, "fixed.a_*" outside [0, 1],
  /// "priors.<muscle>.mean" outside [0, 1] or ".sigma" not > 0.
  void validate() const;
};


class GlottisMisfit {
public:
  /// Validates the settings, the observation (against the fold's rest length) and the
  /// parameters; throws InvalidInput.
  GlottisMisfit(const CoupledSettings& settings, GlottisObservation observation, FitParameters parameters);
  /// A misfit of the same problem with its own model and caches (counters from zero), for
  /// another thread.
  GlottisMisfit(const GlottisMisfit& other);
  GlottisMisfit& operator=(const GlottisMisfit&) = delete;
  ~GlottisMisfit();

  int parameters() const { return static_cast<int>(free_.size()); }
  int residuals() const { return data_residuals() + static_cast<int>(prior_rows_.size()); }
  /// Rows of the profile and the features (not the priors), first in r.
  int data_residuals() const { return observation_.points() + feature_rows_; }
  const std::vector<Muscle>& free_muscles() const { return free_; }  ///< the muscle of each parameter p[j]
  const GlottisObservation& observation() const { return observation_; }
  const CoupledSettings& settings() const { return settings_; }
  Activations activations(const double* p) const;

  /// Residuals r at p (free activations in free_muscles()' order) and, with J, dr/dp
  /// (residuals() × parameters()). False when the point solve does not succeed (r unset).
  bool evaluate(const double* p, Eigen::VectorXd& r, Eigen::MatrixXd* J);
  /// The point solve behind the last successful evaluate().
  const CoupledSolution& solution() const { return solution_; }
  /// RMS of model minus observed half-gap over the observed points [m] from residuals r (NaN
  /// without points).
  double rms_m(const Eigen::VectorXd& r) const;
  /// The model's half-gap at x1 [m] at the last successful evaluate() and its derivative in
  /// the free activations (size(x1) × parameters()) [m per unit activation].
  void half_gaps(const std::vector<double>& x1_m, Eigen::VectorXd& gap_m, Eigen::MatrixXd& d_gap_dp);
  /// The glottal-frame x1 of the fold's posterior end at the last evaluate() [m].
  double fold_end_x1_m();

  /// The data residuals (profile and features, no priors) of the fold under the beam load
  /// `drive` = (ε̄, θ_G [rad], a_ta) alone, from a beam solve without the posture: the shape
  /// depends on the activations only through that load under one-way coupling
  /// (docs/inverse.md §10). The joint state that carries the load into the frame is any with
  /// those posture outputs (the drive's Newton on the joints, min-norm steps; the posture's
  /// balance is not solved). False when the beam solve fails or the load is outside the
  /// model's range. Counted in beam_solves(), not point_solves(); the next evaluate()
  /// solves afresh (or from the kept solutions).
  bool evaluate_drive(const BeamLoad& drive, Eigen::VectorXd& r);
  int beam_solves() const { return beam_solves_; }
  double beam_seconds() const { return beam_seconds_; }  ///< in evaluate_drive's solves [s]

  /// Asked before every new point solve: true refuses it (evaluate() returns false). Copies
  /// keep it.
  void set_stop(std::function<bool()> stop) { stop_ = std::move(stop); }

  /// Adds another misfit's counters (solves, sensitivities, seconds) to these.
  void add_counters(const GlottisMisfit& other);
  int point_solves() const { return solves_; }  ///< new solves (repeated points are kept)
  /// Of the point solves, those whose posture ran the odeint relaxation (the Newton failed:
  /// about 100 ms each on the vocal processes' collision switch).
  int posture_relaxations() const { return relaxations_; }
  /// Of which those that ended after the stop (set_stop) was asked for: they were running then.
  int solves_after_stop() const { return solves_after_stop_; }
  int sensitivity_evaluations() const { return jacobians_; }
  double solve_seconds() const { return solve_seconds_; }              ///< in point solves [s]
  double sensitivity_seconds() const { return sensitivity_seconds_; }  ///< in sensitivities [s]

private:
  CoupledSettings settings_;
  GlottisObservation observation_;
  FitParameters parameters_;
  std::vector<Muscle> free_;
  std::vector<Muscle> prior_rows_;  // muscles with a prior, in row order
  int feature_rows_ = 0;
  double observed_end_x1_m_ = 0;  // the largest observed x1, with ObservationExtent::whole [m]
  CoupledModel model_;
  CoupledProblem problem_;
  CoupledSolution solution_;
  Eigen::VectorXd x_, warm_u_;
  JointState<double> warm_q_{};  // the posture of the last solve, when it converged
  bool have_q_ = false;
  static constexpr std::size_t kRecent = 8;
  std::vector<std::pair<std::vector<double>, CoupledSolution>> recent_;  // the last solutions by p
  std::vector<double> last_p_;
  bool have_solution_ = false;
  Eigen::MatrixXd dx_dp_;  // state tangent per free activation, at last_p_ (when dx_valid_)
  bool dx_valid_ = false;
  std::function<bool()> stop_;
  int solves_ = 0, solves_after_stop_ = 0, jacobians_ = 0, beam_solves_ = 0, relaxations_ = 0;
  double solve_seconds_ = 0, sensitivity_seconds_ = 0, beam_seconds_ = 0;
  // evaluate_drive: its own beam and solver (set up on first use), warm starts.
  std::unique_ptr<HermiteBeam> drive_beam_;
  std::unique_ptr<BeamSolver> drive_solver_;
  Eigen::VectorXd drive_u_;
  JointState<double> drive_q_{};
  BeamLoad last_drive_{};
  Eigen::VectorXd drive_r_;
  bool have_drive_r_ = false;

  bool solve_at(const double* p);
  void state_tangent();
  void feature_values(const Eigen::VectorXd& x, double* out);
};

/// A noise-free observation of the model at activations `a`: `points` ≥ 2 values of x1 evenly
/// from `from` to `to` (fractions of the fold's x1 extent, 0 ≤ from < to ≤ 1) with the model's
/// half-gap x2 there, noise_m = `noise_m` (the standard deviation a caller's added noise will
/// have) — for simulation studies and round trips. Throws InvalidInput, or SolverFailure when the
/// point solve at `a` does not succeed.
GlottisObservation observe_model(const CoupledSettings& settings, const Activations& a, double from, double to,
                                 int points, double noise_m = 20e-6);

}  // namespace vfbeam
