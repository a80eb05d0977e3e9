#pragma once
/// \file beam_run.hpp
/// One beam run as the command line sees it (`vfbeam beam`): its options, its result and
/// run_beam (their JSON/CSV rendering: vfbeam/io/beam_summary.hpp).
#include <string>
#include <vector>

#include "vfbeam/core/beam_parameters.hpp"
#include "vfbeam/core/glottal_pattern.hpp"
#include "vfbeam/core/section.hpp"
#include "vfbeam/solvers/beam/beam_solution.hpp"
#include "vfbeam/solvers/beam/discretisation_error.hpp"
#include "vfbeam/solvers/beam/beam_solver.hpp"

namespace vfbeam {

struct BeamOptions {
  BeamParameters params;
  BeamLoad load;
  int elements = 100;
  AnteriorCondition anterior = AnteriorCondition::full;
  PatternOptions pattern;
  BeamSolverOptions solver;
  /// > 0: refine the mesh from `elements` until the discretisation error's estimate is at most
  /// this [m], in [kMinAccuracy_m, kMaxAccuracy_m]; 0: the mesh of `elements`.
  double accuracy_m = 0;
};

inline constexpr double kMinAccuracy_m = 1e-9;  ///< the smallest accuracy a mesh is chosen for [m]
inline constexpr double kMaxAccuracy_m = 1e-4;  ///< the largest [m]

struct BeamResult {
  SectionProperties section;
  BeamSolverResult result;
  BeamSolution solution;
  int elements = 0;                     ///< the mesh solved (chosen by accuracy_m when given)
  DiscretisationEstimate discretisation;  ///< also in solution.discretisation_error_m
};

/// Validate, set up, solve, post-process. Throws InvalidInput for bad input.
BeamResult run_beam(const BeamOptions& in);

/// Deprecated: the names before the entry points' one convention (docs/layout.md, "Entry points").
using BeamRunInput [[deprecated("use BeamOptions")]] = BeamOptions;
using BeamRunOutput [[deprecated("use BeamResult")]] = BeamResult;

}  // namespace vfbeam
