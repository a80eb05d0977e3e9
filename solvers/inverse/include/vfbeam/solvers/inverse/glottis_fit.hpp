#pragma once
/// \file glottis_fit.hpp
/// The inverse problem: which muscle activations explain an observed glottis. Bounded
/// nonlinear least squares on GlottisMisfit's residuals with Ceres Solver (trust region,
/// Levenberg–Marquardt, exact sensitivities), from several starting points spread over the
/// box by a Halton sequence; the local solutions are clustered and every distinct minimum is
/// reported, best first, with its identifiability (identifiability.hpp), linearised 95 %
/// intervals per activation and the one-sigma band of the fitted half-gap.
#include <array>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "vfbeam/solvers/base/progress.hpp"
#include "vfbeam/solvers/inverse/glottis_misfit.hpp"
#include "vfbeam/solvers/inverse/identifiability.hpp"

namespace vfbeam {

struct FitOptions {
  FitParameters parameters;                      ///< free muscles, fixed values, priors
  PerMuscle<double> lower{0, 0, 0, 0, 0};    ///< bounds per muscle [-], within [0, 1]
  PerMuscle<double> upper{1, 1, 1, 1, 1};
  int starts = 16;                 ///< starting points (Halton points in the box), ≥ 1
  /// Candidates per start screened by one point solve each (a coarse batch): the starts are
  /// the lowest-cost candidates that lie apart; 1 takes the first `starts` Halton points.
  int screening = 4;
  int max_iterations = 100;        ///< Ceres iterations per start
  double cluster_tolerance = 0.02; ///< two local minima are one when no activation differs by more [-]
  int threads = 0;                 ///< starts run in parallel on this many threads (0: the machine's cores)
  int band_points = 41;            ///< points of the one-sigma band along the fitted fold, ≥ 2
  /// Profile-likelihood intervals (true) for every minimum within the 95 % threshold of the
  /// best (the best's being the union of theirs), or linearised ones only (false); the other
  /// minima's are linearised.
  bool profile_intervals = true;
  /// Asked before every new point solve of the starts, the screening and the profiles (from
  /// any thread: it must be thread-safe); true stops the fit there, as a progress callback's
  /// false does: status interrupted, the minima found so far described with linearised
  /// intervals (one solve each). Empty: never.
  std::function<bool()> should_stop;
  /// The reduced search (docs/inverse.md §10) where it applies: all five activations free, no
  /// priors, one-way coupling. The global search then runs in the beam's drive (ε̄, θ_G, a_ta)
  /// on beam solves, its minima are mapped back to activations and polished by the coupled
  /// fit, and the profile intervals and families follow the posture's level sets. false (or
  /// where it does not apply) is the search in the activations (FitResult::search says
  /// which ran, and why).
  bool reduced_search = true;
  /// The reduced search's profile interval ends checked by coupled solves (docs/inverse.md §10,
  /// "Checked ends"): at each end coupled fits with that activation held there and the other
  /// four fitted; an end where they stay above the threshold plus a margin of 1.92 moves back
  /// toward the minimum, only as far as such fits show it outside, and an end where one
  /// reaches it steps outward to the first point shown outside (or its bound). false: the ends
  /// of the drive's linearised cost, unchecked (too wide or too narrow).
  bool check_interval_ends = true;
  /// 0: the fit on the mesh of CoupledSettings::elements; else in [1e-9, 1e-4] m: fitted again
  /// on the mesh elements_for_accuracy predicts from the largest discretisation error's
  /// estimate of the reported solutions, until it is at most this (FitResult::elements,
  /// fit_runs, discretisation_error_m).
  double accuracy_m = 0.0;
  int profile_bisections = 8;      ///< bisections per interval end, in [1, 50] (the end to ~range/2⁶,
                                   ///< then interpolated linearly in the cost)
  /// Throws InvalidInput: "bounds.<muscle>" unless 0 ≤ lower < upper ≤ 1 for free muscles,
  /// "starts" outside [1, 10000], "screening" outside [1, 100], "max_iterations" outside [1, 10000], "cluster_tolerance"
  /// outside (0, 1], "threads" outside [0, 256], "band_points" outside [2, 10000], "accuracy_m"
  /// neither 0 nor in [1e-9, 1e-4], and those of parameters.validate().
  void validate() const;
};

struct ActivationInterval {
  double lower = 0, upper = 0;  ///< [-], clipped to the bounds
};

/// How a solution's intervals were found (the JSON's interval_method: "profile", "linearised").
enum class IntervalMethod {
  linearised,  ///< a ± 1.96 √C_kk from the linearised covariance
  profile,     ///< the profile likelihood
};
const char* to_string(IntervalMethod m);

struct FitSolution {
  Activations activations;
  double cost = 0;       ///< ½ Σ r² over every residual, priors included [-]
  double rms_m = 0;      ///< RMS of model minus observed half-gap over the observed points [m] (NaN without points)
  /// Goodness of fit: χ² = Σ r² over the data residuals (points and features, priors
  /// excluded), with ν = data residuals − rank of their sensitivities (singular values above
  /// kSensitivityRankTolerance of the largest) degrees of freedom.
  double chi2 = 0;               ///< [-]
  int degrees_of_freedom = 0;    ///< ν (≤ 0: as many determined combinations as data, no test)
  double chi2_per_dof = 0;       ///< χ²/ν [-] (NaN when ν ≤ 0)
  /// P(χ²_ν ≥ χ²): the probability of a misfit at least this large were the model right and
  /// the noise as stated (NaN when ν ≤ 0). Below kFitProbabilityWarning the solution warns.
  double fit_probability = 0;
  Pattern pattern = Pattern::open;
  /// 95 % intervals per activation (a fixed muscle's is its value): the profile likelihood's
  /// where interval_method is "profile" (minima within the threshold; for the best, the union
  /// over them), {a_k : min over the other activations of the cost ≤
  /// best cost + ½ χ²₁(0.95)} within the bounds (through the undetermined directions too);
  /// else the linearised ones.
  PerMuscle<ActivationInterval> intervals;
  IntervalMethod interval_method = IntervalMethod::linearised;
  /// a ± 1.96 √C_kk with C = (SᵀS)⁻¹ (priors included), clipped to the bounds; the whole box
  /// for a muscle in an undetermined direction.
  PerMuscle<ActivationInterval> linearised_intervals;
  PerMuscle<bool> at_bound{};               ///< the activation sits on a bound (within 1e-6)
  Identifiability identifiability;              ///< of the data rows (priors excluded)
  int starts = 0;                               ///< starting points that ended in this minimum
  /// The range of each activation over the starts merged into this minimum [-]: those within
  /// cluster_tolerance of it and those whose fitted residuals agree with its own (RMS
  /// difference ≤ 0.01): other activations that explain the observation as well, along the
  /// undetermined directions. A fixed muscle's is its value.
  PerMuscle<ActivationInterval> family;
  CoupledSolution solution;                     ///< the point solve at the activations
  /// The fitted half-gap along the fold with its one-sigma band from the activations'
  /// linearised covariance: x1 [m], x2 [m], σ [m] (NaN where a direction is undetermined).
  std::vector<double> band_x1_m, band_gap_m, band_sigma_m;
  std::vector<std::string> warnings;
};

struct FitResult {
  SolverStatus status = SolverStatus::max_iterations;  ///< converged when at least one start converged
  std::string message;
  std::vector<FitSolution> solutions;  ///< distinct minima, lowest cost first
  std::vector<Muscle> free_muscles;    ///< the fitted muscles, in model order
  int starts = 0;                ///< starting points run
  int starts_converged = 0;      ///< of which Ceres reported convergence
  int evaluations = 0;           ///< point solves (residual evaluations at new activations)
  int screening_evaluations = 0; ///< of which for screening the candidate starts (and the box's corners)
  int interval_evaluations = 0;  ///< of which for the profile-likelihood intervals (after the starts)
  int sensitivity_evaluations = 0;  ///< Jacobians (one factorisation and one back-solve per free activation)
  /// Point solves after the stop was asked for (should_stop or the progress callback): those
  /// already running and one per reported minimum, to describe it.
  int evaluations_after_stop = 0;
  double solve_seconds = 0;      ///< in point solves, summed over threads [s]
  double sensitivity_seconds = 0;///< in sensitivities, summed over threads [s]
  double seconds = 0;            ///< wall clock [s]
  /// Which global search ran: "reduced" (in the drive (ε̄, θ_G, a_ta), docs/inverse.md §10) or
  /// "activations" (multi-start in the free activations, §5); search_note says why the
  /// reduced one did not apply (empty when it ran).
  std::string search = "activations";
  std::string search_note;
  int beam_solves = 0;           ///< beam solves without the posture (the reduced search), not in evaluations
  int posture_solves = 0;        ///< posture solves without the beam (the reduced search's maps), not in evaluations
  /// Posture solves (coupled point solves and maps) that fell back on the odeint relaxation: on
  /// the collision switch about 100 ms each, the largest cost of a fit near it.
  int posture_relaxations = 0;
  int drive_starts = 0;          ///< local fits in the drive (the reduced search)
  int drive_minima = 0;          ///< distinct minima in the drive, each mapped to activations and polished
  int interval_ends_checked = 0; ///< reduced-search interval ends checked by coupled constrained fits
  int interval_ends_moved = 0;   ///< of which moved: inward (the checks' costs above the threshold) or out to the bound
  int interval_check_fits = 0;   ///< constrained coupled fits run for those checks (their solves are in interval_evaluations)
  int elements = 0;              ///< the mesh of the reported solutions
  int fit_runs = 1;              ///< fits run (more than one under FitOptions::accuracy_m; the counters are the last run's)
  /// The largest discretisation error's estimate over the reported solutions [m] (NaN when one
  /// has none or there is no solution).
  double discretisation_error_m = std::numeric_limits<double>::quiet_NaN();
};

/// The i-th point (i ≥ 0) of the Halton sequence in `dimensions` ≤ 5 (bases 2, 3, 5, 7, 11),
/// skipping the sequence's origin: coordinates in (0, 1).
std::array<double, 5> halton_point(int i, int dimensions);

/// Singular values of the sensitivities below this fraction of the largest do not count toward
/// their rank (the degrees of freedom of the goodness of fit).
inline constexpr double kSensitivityRankTolerance = 1e-6;
/// A fit probability below this is a misfit too large for the stated noise: a warning.
inline constexpr double kFitProbabilityWarning = 1e-3;

/// ½ χ²₁(0.95): the cost above the best's that bounds the 95 % profile-likelihood intervals.
inline constexpr double kProfileThreshold95 = 1.9207294103470313;

/// Fit. `progress` is called per finished start (`done` of `total` starts, the line in
/// `message`: "start 3/16: converged, cost …"), per finished drive start of the reduced search,
/// once per 256 screened candidates and once after the interval checks (`lambda` NaN);
/// returning false stops (status
/// interrupted, the minima so far kept, with linearised intervals). An observed x1 beyond the
/// fold's posterior end at its longest within the bounds (point solves at the box's corners,
/// 2 % margin) is InvalidInput("x1_m[i]", …), as are bad settings, observation or options. Throws InvalidInput for bad settings, observation or
/// options.
FitResult run_fit(const CoupledSettings& settings, const GlottisObservation& observation, const FitOptions& options,
                  const ProgressCallback& progress = {});

/// Deprecated: the name before the entry points' one convention (docs/layout.md, "Entry points").
[[deprecated("use run_fit")]] inline FitResult fit_activations(const CoupledSettings& settings,
                                                               const GlottisObservation& observation,
                                                               const FitOptions& options,
                                                               const ProgressCallback& progress = {}) {
  return run_fit(settings, observation, options, progress);
}
/// Deprecated: the old name and the progress line alone (Progress::message); use run_fit with a
/// ProgressCallback.
[[deprecated("use run_fit(settings, observation, options, const ProgressCallback&)")]]
inline FitResult fit_activations(const CoupledSettings& settings, const GlottisObservation& observation,
                                 const FitOptions& options, const std::function<bool(const std::string&)>& progress) {
  return run_fit(settings, observation, options, progress_lines(progress));
}

}  // namespace vfbeam
