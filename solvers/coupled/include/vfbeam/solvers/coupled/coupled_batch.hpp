#pragma once
/// \file coupled_batch.hpp
/// Point solves of the coupled model for many activation vectors (a study over muscle
/// combinations), spread over threads. Every row is solved cold and independently of the
/// others, so the result does not depend on the number of threads or on the row order.
#include <cstddef>
#include <functional>
#include <vector>

#include "vfbeam/core/glottal_pattern.hpp"
#include "vfbeam/core/posture_model.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"
#include "vfbeam/solvers/base/progress.hpp"
#include "vfbeam/solvers/base/solver_status.hpp"

namespace vfbeam {

struct BatchOptions {
  int threads = 0;  ///< worker threads; 0: one per hardware thread
  /// Called after each row (Progress::done rows of Progress::total), from the worker that
  /// finished it, one call at a time. Returning false stops the batch: the rows being solved
  /// finish, the rows not started keep the status interrupted, and BatchResult::interrupted is
  /// set.
  ProgressCallback progress;
  /// 0: every row on the mesh of CoupledSettings::elements; else in [1e-9, 1e-4] m: each row on
  /// the first mesh from there up whose discretisation error's estimate is at most this
  /// (AccurateSolver), BatchRow::elements the mesh solved.
  double accuracy_m = 0.0;
  void validate() const;  ///< throws InvalidInput naming the field
};

/// The outcome of one point solve, as a study tabulates it.
struct BatchRow {
  Activations activations;
  SolverStatus status = SolverStatus::interrupted;  ///< of the coupled solve (the beam's, or the posture's when it failed)
  SolverStatus posture_status = SolverStatus::interrupted;
  PostureOutputs posture;        ///< ε̄, θ_G [rad], ξ02 [m], …
  SectionProperties section;     ///< μ_c [N·m²], the induced moments [N·m], …
  BeamSolution shape;            ///< labels, gaps, contact measures; without its nodal fields
                                 ///< and profile (nodes, profile_s, profile_gap_m are empty)
  int elements = 0;              ///< the mesh the row was solved on (0: not solved)
};

struct BatchResult {
  std::vector<BatchRow> rows;    ///< in the order of the input
  std::size_t succeeded = 0;     ///< rows whose status is a usable solution (succeeded())
  int threads = 1;               ///< threads used
  double seconds = 0;            ///< wall-clock time [s]
  bool interrupted = false;      ///< the progress callback stopped the batch
};

/// Solves every activation vector (each is validated; an invalid one throws InvalidInput
/// before any solve starts).
BatchResult run_batch(const CoupledSettings& settings, const std::vector<Activations>& activations,
                      const BatchOptions& options = {});

/// Deprecated: the name before the entry points' one convention (docs/layout.md, "Entry points").
[[deprecated("use run_batch")]] inline BatchResult solve_batch(const CoupledSettings& settings,
                                                               const std::vector<Activations>& activations,
                                                               const BatchOptions& options = {}) {
  return run_batch(settings, activations, options);
}

}  // namespace vfbeam
