#include "vfbeam/solvers/base/solver_status.hpp"

namespace vfbeam {

const char* to_string(SolverStatus s) {
  switch (s) {
    case SolverStatus::converged: return "converged";
    case SolverStatus::precision_limited: return "precision_limited";
    case SolverStatus::precision_insufficient: return "precision_insufficient";
    case SolverStatus::max_iterations: return "max_iterations";
    case SolverStatus::line_search_failed: return "line_search_failed";
    case SolverStatus::linear_solver_failed: return "linear_solver_failed";
    case SolverStatus::time_limit: return "time_limit";
    case SolverStatus::non_finite: return "non_finite";
    case SolverStatus::sliding_equilibrium: return "sliding_equilibrium";
    case SolverStatus::interrupted: return "interrupted";
    case SolverStatus::homotopy_failed: return "homotopy_failed";
  }
  return "?";
}

}  // namespace vfbeam
