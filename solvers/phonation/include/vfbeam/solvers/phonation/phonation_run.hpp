#pragma once
/// \file phonation_run.hpp
/// A whole phonation run from five muscle activations: the posture (held at its static
/// equilibrium, or integrated from rest by the original fixed-step scheme and updated every
/// 5 samples, docs/phonation.md §2 and choice 5), the body-cover rules, the sample loop and the
/// measures.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vfbeam/core/beam_parameters.hpp"
#include "vfbeam/core/phonation/body_cover_parameters.hpp"
#include "vfbeam/core/glottal_pattern.hpp"
#include "vfbeam/core/phonation/tract_area_function.hpp"
#include "vfbeam/core/posture_equations.hpp"
#include "vfbeam/core/posture_parameters.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"
#include "vfbeam/solvers/phonation/phonation_measures.hpp"
#include "vfbeam/solvers/phonation/phonation_signals.hpp"

namespace vfbeam::phonation {

/// The rest glottis of the folds (docs/phonation.md §1 choice 1).
enum class GlottisModel { triangular, beam };
/// How the posture enters (docs/phonation.md §1 choice 5).
enum class PostureMode { static_equilibrium, transient };
const char* to_string(GlottisModel g);  ///< "triangular", "beam"
const char* to_string(PostureMode p);   ///< "static", "transient"

struct PhonationOptions {
  Activations activations;
  double lung_pressure_Pa = 800.0;   ///< P_L [Pa], in [0, 20000]
  double ramp_s = 0.04;              ///< quarter-sine ramp of P_L [s] (the reference's 40 ms)
  double duration_s = 0.5;           ///< simulated time [s], in (0, 60]
  double analysis_s = 0.2;           ///< analysed tail [s], in (0, duration_s]
  /// `beam` under `transient` re-solves the beam (warm-started) at every posture update.
  GlottisModel glottis = GlottisModel::beam;
  PostureMode posture = PostureMode::static_equilibrium;
  /// The posture model (set, overrides, the arytenoid collision switch and search) and, for the
  /// beam glottis, the coupled beam (its parameters, mesh of `elements` in [10, 2000], anterior
  /// condition, closure threshold); the body-cover rules use the beam's L0 (choice 7).
  CoupledSettings coupled;
  int posture_interval_samples = 5;  ///< transient: posture step every this many samples
  TractAreaFunction vocal_tract = vowel_tract("A");
  TractAreaFunction subglottal = subglottal_tract();
  bool noise = true;
  std::uint64_t seed = 1;
  bool reference_compatible = false;
  double distance_m = 0.0;           ///< microphone distance for spl_db [m], in [0, 100]
  bool record_signals = true;        ///< keep every sample in the result
  /// The body-cover rest length L0 [m] in [1 mm, 50 mm]; empty: the model's (triangular: the
  /// TBCM's 16 mm; beam: the beam's L0, choice 7). The `voice` study gives the triangular
  /// model the beam's, so that the two folds have the same length.
  std::optional<double> fold_rest_length_m;
  /// Throws InvalidInput naming the field ("lung_pressure_Pa", "duration_s", "analysis_s",
  /// "a_lca"…, "vocal_tract", "glottis", …).
  void validate() const;
};

enum class PhonationStatus {
  converged,  ///< the run completed
  unstable,   ///< the fold state left the physical range (non-finite or |x| > 5 cm)
  failed,     ///< no run: the posture did not converge, or the model is not available
};
const char* to_string(PhonationStatus s);

struct PhonationCounters {
  long samples = 0;          ///< samples simulated
  long posture_updates = 0;  ///< posture steps and body-cover recomputations
  long beam_solves = 0;      ///< beam glottis: coupled-beam solves (1 under static)
  double beam_seconds = 0;   ///< wall-clock time of those solves [s]
};

/// The rest glottis a run phonates from (the JSON's `rest_glottis`).
struct RestGlottis {
  GlottisModel model = GlottisModel::triangular;
  double length_m = 0;       ///< fold length L_g [m]
  double xi02_m = 0;         ///< vocal-process half-width ξ02 [m]
  double pgo_area_m2 = 0;    ///< posterior glottal opening (TBCM wall, docs/phonation.md §3) [m²]
  Pattern pattern = Pattern::open;  ///< closure pattern of the rest half-gap (glottal_pattern.hpp)
  std::vector<double> x1_m, x2_m;   ///< the rest profile: position along the fold, half-gap [m]
};

/// The triangular rest glottis of parameters p: half-gap max(0, ξ02)·z/L on 21 points.
RestGlottis triangular_rest_glottis(const BodyCoverParameters& p);

struct PhonationResult {
  PhonationStatus status = PhonationStatus::failed;
  std::string message;
  PhonationCounters counters;
  PhonationSignals signals;      ///< empty unless options.record_signals
  PhonationMeasures measures;    ///< on the last analysis_s seconds (status converged)
  BodyCoverParameters parameters;  ///< the body-cover parameters at the end of the run
  PostureOutputs posture;          ///< the posture at the end of the run
  RestGlottis rest_glottis;        ///< the rest glottis (at the end of the run for transient)
  std::vector<std::string> warnings;
  double seconds = 0.0;          ///< wall-clock time of the run [s]
  std::string brief_report() const;
};

PhonationResult run_phonation(const PhonationOptions& options);

}  // namespace vfbeam::phonation
