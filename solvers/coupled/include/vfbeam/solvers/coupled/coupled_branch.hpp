#pragma once
/// \file coupled_branch.hpp
/// The sweep driver: the branch of CoupledProblem (coupled_problem.hpp, included here for the
/// code that found it in this header) traced from λ = 0 to 1 with its events (pattern changes,
/// onset and loss of contact, vocal-process closure), its points and options.
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "vfbeam/continuation/engine.hpp"
#include "vfbeam/solvers/base/progress.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"
#include "vfbeam/solvers/coupled/coupled_problem.hpp"

namespace vfbeam {

/// One point of a traced branch, with what the sweep reports.
struct BranchPoint {
  double lambda = 0;
  Activations activations;
  continuation::PointKind kind = continuation::PointKind::regular;
  std::optional<continuation::Event> event;  ///< the engine's record, for kinds event and fold
  bool requested = false;  ///< λ is one of SweepOptions::at
  /// Empty on the traced branch; for a requested λ inside a jump, which has no point on the
  /// branch: "point solve: " and the status of its point solve.
  std::string note;
  PostureOutputs posture;
  SectionProperties section;
  BeamSolution shape;
  Eigen::VectorXd u;     ///< free beam unknowns
};

/// What happened at a branch event (the CSV's and JSON's `kind`, as to_string names it).
enum class BranchEventKind {
  pattern_change,         ///< the glottal pattern changes (detail "from->to")
  contact_onset,          ///< the fold touches the midline
  contact_loss,           ///< the fold leaves the midline
  vocal_process_closure,  ///< the vocal processes meet (ξ02 crosses 0 downwards)
  vocal_process_opening,  ///< the vocal processes part (ξ02 crosses 0 upwards)
  discontinuity,          ///< the branch jumps (the posture balance at the collision switch)
  fold,                   ///< the branch turns back in λ
};
/// "pattern_change", "contact_onset", …, the names of the enumerators.
const char* to_string(BranchEventKind k);

struct BranchEvent {
  BranchEventKind kind = BranchEventKind::pattern_change;
  double lambda = 0;     ///< the first point with the new state (discontinuity: the jump's far end)
  /// The nearest λ known with the old state: |lambda − lambda_before| bounds the location
  /// error (event_tol, or inside a jump the width of a gap without a branch point);
  /// discontinuity: the λ where the jump starts.
  double lambda_before = 0;
  bool in_jump = false;  ///< located by point solves between the ends of a jump
  Activations activations;
  std::string detail;    ///< e.g. "bowed->hourglass"
};

/// The continuation options of a sweep unless a library user sets others: a cubic predictor,
/// chord Newton, corrector tolerance 1e-9 in at most 15 iterations (5 targeted), steps from
/// 0.02 (capped at max_step) down to 1e-6, events to 1e-6 in λ, and jumps of up to 0.1 in λ
/// over the collision switch (ξ02 = 0), where the posture balance is discontinuous; the
/// largest step is 0.05.
continuation::Options default_sweep_engine_options();

struct SweepOptions {
  ActivationPath path;
  std::vector<double> at;      ///< λ values with an exact point (and a profile file)
  /// The continuation options; engine.max_step is the largest arclength step (default 0.05, in
  /// [1e-6, 1]). The sweep owns three: λ runs over [0, 1] (engine.lambda_min,
  /// engine.lambda_max) and output_at comes from `at`; those must be left at their defaults,
  /// and engine.direction must be +1.
  continuation::Options engine = default_sweep_engine_options();
  /// 0: the branch on the mesh of CoupledSettings::elements; else in [1e-9, 1e-4] m: traced
  /// again on finer meshes (elements_for_accuracy from the worst point's estimate) until every
  /// point's discretisation error's estimate is at most this (SweepResult::elements, traces).
  double accuracy_m = 0.0;
  void validate() const;       ///< throws InvalidInput naming the field (e.g. "engine.min_step")
};

struct SweepResult {
  continuation::Status status = continuation::Status::finished;
  std::string message;
  std::vector<BranchPoint> points;
  std::vector<BranchEvent> events;
  int corrector_failures = 0;
  continuation::WorkCounters work;  ///< the continuation engine's
  double seconds = 0;
  std::vector<std::string> warnings;  ///< branch_warnings of this result, then a sentence per requested λ inside a jump whose point solve failed
  int elements = 0;  ///< the mesh of the branch
  int traces = 1;    ///< branches traced (more than one under SweepOptions::accuracy_m)
  /// The largest discretisation error's estimate over the points [m] (NaN when one has none).
  double discretisation_error_m = 0.0;
};

/// Sentences on what limits a traced branch's validity: branch points whose slope exceeds
/// kSmallDeflectionSlopeBound, bordered solves that took the slower sparse-LU path.
std::vector<std::string> branch_warnings(const SweepResult& r);

/// Trace the branch from λ = 0 to λ = 1. `progress` sees every accepted point (Progress::lambda,
/// done: the points so far); returning false stops the sweep there (status
/// stopped_by_callback, the points so far kept).
SweepResult run_sweep(const CoupledSettings& settings, const SweepOptions& options,
                      const ProgressCallback& progress = {});
/// Deprecated: the callback of λ alone; use the ProgressCallback overload (Progress::lambda).
[[deprecated("use run_sweep with a ProgressCallback (Progress::lambda)")]]
SweepResult run_sweep(const CoupledSettings& settings, const SweepOptions& options,
                      const std::function<bool(double)>& progress);

}  // namespace vfbeam
