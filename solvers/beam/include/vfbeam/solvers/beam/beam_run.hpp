#pragma once
/// \file beam_run.hpp
/// One beam run as the command line sees it: inputs, the solve, and its JSON/CSV rendering.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vfbeam/core/beam_parameters.hpp"
#include "vfbeam/core/glottal_pattern.hpp"
#include "vfbeam/core/section.hpp"
#include "vfbeam/solvers/beam/beam_solution.hpp"
#include "vfbeam/solvers/beam/discretisation_error.hpp"
#include "vfbeam/solvers/beam/beam_solver.hpp"

namespace vfbeam {

struct BeamRunInput {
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

struct BeamRunOutput {
  SectionProperties section;
  BeamSolverResult result;
  BeamSolution solution;
  int elements = 0;                     ///< the mesh solved (chosen by accuracy_m when given)
  DiscretisationEstimate discretisation;  ///< also in solution.discretisation_error_m
};

/// Validate, set up, solve, post-process. Throws InvalidInput for bad input.
BeamRunOutput run_beam(const BeamRunInput& in);

/// JSON summary (keys documented in the README); `warnings` lists the solution's, then
/// `extra_warnings` (the front end's).
nlohmann::json beam_summary_json(const BeamRunInput& in, const BeamRunOutput& out,
                                 const std::vector<std::string>& extra_warnings = {});
/// CSV, one row per node: x,w,dw,d2w,Mc,q,x1,x2 (SI units).
std::string beam_profile_csv(const BeamRunOutput& out);
std::string beam_profile_csv(const BeamSolution& solution);

}  // namespace vfbeam
