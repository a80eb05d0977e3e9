#pragma once
/// \file discretisation_error.hpp
/// How far a beam solution on N elements is from the converged solution: the half-gap x2 on
/// the mesh of N/2 elements compared with the solution's at the coarse mesh's nodes, scaled
/// by Richardson's rule with the elements' order of convergence (docs/beam.md §11):
///   e_N ≈ max_k |x2_N(x_k) − x2_{N/2}(x_k)| / ((N / N_c)^p − 1),
/// p = 4 for the Euler–Bernoulli Hermite element and 2 for the Timoshenko one (the nodal
/// orders observed, contact included, in tests/solvers/beam/discretisation_error_test.cpp). One
/// solve on the coarse mesh, from the solver's own start (a start at the solution's nodal
/// values can meet the coarse residual tolerance at once and report 0).
#include <limits>

#include <Eigen/Core>

#include "vfbeam/core/beam_parameters.hpp"
#include "vfbeam/core/section.hpp"
#include "vfbeam/solvers/beam/beam_solver.hpp"
#include "vfbeam/solvers/beam/hermite_beam.hpp"

namespace vfbeam {

/// The order p of the nodal half-gap's error in the element size h [-].
int discretisation_order(BeamTheory theory);

struct DiscretisationEstimate {
  /// The estimated largest error of the half-gap x2 along the fold [m]; NaN when it could not
  /// be estimated (one element, or the coarse solve did not succeed).
  double error_m = std::numeric_limits<double>::quiet_NaN();
  int elements = 0;         ///< N, the solution's mesh
  int coarse_elements = 0;  ///< N_c = ⌊N/2⌋
  int order = 0;            ///< p
  SolverStatus coarse_status = SolverStatus::max_iterations;
};

/// The estimate for the solution `u` (free unknowns of HermiteBeam(elements, anterior) with
/// `params` and `load`). One solve of the coarse mesh with `solver`.
DiscretisationEstimate estimate_discretisation_error(const BeamParameters& params, const BeamLoad& load,
                                                     AnteriorCondition anterior, int elements, const Eigen::VectorXd& u,
                                                     const BeamSolverOptions& solver = {});

/// The smallest mesh (of those tried, from `elements` up) whose estimate is at most
/// `accuracy_m`: each step predicts N from the last estimate with the order p (and a 20 %
/// margin), so that a smooth case needs one or two refinements. Returns the chosen N, at most
/// kMaxBeamElements.
int elements_for_accuracy(double accuracy_m, int elements, const DiscretisationEstimate& estimate);
/// The same for a result whose largest estimate over its points is `error_m` [m], of the order
/// of `theory` (a sweep's branch, a fit's solutions).
int elements_for_accuracy(double accuracy_m, int elements, double error_m, BeamTheory theory);

}  // namespace vfbeam
