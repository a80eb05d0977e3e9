#pragma once
/// \file solver_status.hpp
/// Outcome of an iterative solve. Not converging is a status, never an exception.

namespace vfbeam {

enum class SolverStatus {
  converged,             ///< residual below the requested tolerance
  precision_limited,     ///< the requested tolerance is below the round-off floor of this
                         ///< problem; the residual reached that floor with a settled contact
                         ///< set and the last correction is within the promised accuracy
                         ///< (beam: BeamSolverOptions::precision_limited_accuracy)
  precision_insufficient,  ///< the residual reached its round-off floor, but the last
                           ///< correction shows the solution is not within the promised
                           ///< accuracy there (not usable)
  max_iterations,        ///< iteration cap reached
  line_search_failed,    ///< no step decreased the merit function
  linear_solver_failed,  ///< factorisation failed (singular or non-finite matrix)
  time_limit,            ///< wall-clock or simulated-time limit reached
  non_finite,            ///< a NaN or Inf appeared in the iterate
  sliding_equilibrium,   ///< posture only: the dynamics settle on the collision switch
                         ///< (ξ02 ≈ 0), where the joint balance jumps, so its residual is
                         ///< small but not zero (a usable steady state, reported as such)
  interrupted,           ///< not solved: the caller stopped the run (a progress callback
                         ///< returned false) before this solve started
  homotopy_failed,       ///< two-way coupling only: neither Newton nor the homotopy from the
                         ///< one-way solution reached full coupling (the branch turns back
                         ///< at a fold in the coupling strength, or its steps became too
                         ///< small): no two-way solution connected to the one-way one
};

const char* to_string(SolverStatus s);
/// True for converged, precision_limited and sliding_equilibrium.
inline bool succeeded(SolverStatus s) {
  return s == SolverStatus::converged || s == SolverStatus::precision_limited ||
         s == SolverStatus::sliding_equilibrium;
}

}  // namespace vfbeam
