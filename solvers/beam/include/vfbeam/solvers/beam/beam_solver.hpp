#pragma once
/// \file beam_solver.hpp
/// Semi-smooth Newton with an Armijo line search on the convex energy Π of the discretised
/// contact beam (see hermite_beam.hpp). The sparse symmetric Newton matrix is factorised with
/// CHOLMOD: the symbolic analysis is done once per mesh, every Newton step refactorises
/// numerically.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vfbeam/solvers/beam/energy_ray.hpp"
#include "vfbeam/solvers/beam/hermite_beam.hpp"
#include "vfbeam/solvers/base/solver_status.hpp"
#include "vfbeam/solvers/beam/sparse_ldlt.hpp"

namespace vfbeam {

struct BeamSolverOptions {
  double relative_residual_tol = 1e-9;   ///< stop when ‖R‖ ≤ tol · ‖F‖ (scaled norm, see below), in [1e-16, 1e-2]
  int max_newton_iterations = 60;
  int max_line_search_steps = 40;
  double armijo_c = 1e-4;               ///< sufficient-decrease constant
  /// What precision_limited promises: at the round-off floor, the last Newton correction of
  /// every nodal deflection is at most this fraction of the fold's deflection scale
  /// max(max_k |w_k|, L |tan θ_G|) [–]; a larger one gives precision_insufficient.
  double precision_limited_accuracy = 1e-4;
  /// Throws InvalidInput naming the field.
  void validate() const;
};

/// One Newton iteration, recorded after the step was accepted.
struct NewtonRecord {
  int iteration = 0;
  double residual_norm = 0.0;  ///< scaled ‖R‖ after the step [N·m]
  double energy_J = 0.0;       ///< Π after the step [J]
  double energy_noise_J = 0.0; ///< round-off bound of Π (64 eps × size of its terms) [J];
                               ///< computed only when a trial step failed the Armijo test
                               ///< but lowered the residual with a change of Π within reach
                               ///< of its round-off, else 0
  double step_length = 0.0;    ///< accepted line-search factor α
  int elements_in_contact = 0; ///< at the linearisation point of this step
};

struct BeamSolverResult {
  SolverStatus status = SolverStatus::max_iterations;
  std::string message;
  int newton_iterations = 0;
  int factorizations = 0;
  int energy_evaluations = 0;      ///< evaluations of Π with its residual R (the merit function)
  int ray_evaluations = 0;         ///< evaluations of Π on a line-search ray alone (EnergyRay)
  double residual_norm = 0.0;       ///< final scaled ‖R‖ [N·m]
  double residual_reference = 0.0;  ///< the scale the tolerance multiplies [N·m]
  double residual_floor = 0.0;      ///< estimated round-off floor of ‖R‖ [N·m]
  double initial_energy_J = 0.0;
  /// Largest change of a nodal deflection asked for by the last Newton correction (the
  /// undamped step) [m]: at the round-off floor, the size of the noise left in the deflections.
  double last_correction_m = 0.0;
  /// At the round-off floor: the accuracy precision_limited promises for the deflections [m]
  /// (BeamSolverOptions::precision_limited_accuracy times the deflection scale); else 0.
  double accuracy_bound_m = 0.0;
  std::vector<NewtonRecord> history;
  double assembly_seconds = 0.0, factorization_seconds = 0.0, solve_seconds = 0.0,
         total_seconds = 0.0;
  Eigen::VectorXd u;  ///< best iterate (free unknowns of HermiteBeam)

  std::string brief_report() const;
};

/// Set up once per mesh (pattern and symbolic factorisation), then solve for any problem
/// data set on the beam.
class BeamSolver {
public:
  explicit BeamSolver(BeamSolverOptions options = {});

  /// Solve the beam whose data was set with HermiteBeam::set_problem, starting from u0
  /// (zero when empty; any other size than beam.unknowns() is InvalidInput("u0")). The
  /// symbolic analysis of the Jacobian is redone whenever the beam's sparsity pattern differs
  /// from the one analysed (another mesh or another beam), and reused otherwise. The residual
  /// norm scales the force rows by the element size h so every row is a moment [N·m].
  BeamSolverResult solve(const HermiteBeam& beam, const Eigen::VectorXd& u0 = {});

  /// Scaled residual norm used by the stopping test.
  static double scaled_norm(const HermiteBeam& beam, const Eigen::VectorXd& r);
  /// Estimated round-off floor of the scaled residual norm at u [N·m]: eps times the size of
  /// the terms that cancel in R (|K||u| + |F| + |f_c|); below it the residual carries no
  /// information.
  static double residual_floor(const HermiteBeam& beam, const Eigen::VectorXd& u);
  /// An upper bound of residual_floor(beam, u) from the scaled norm of the residual R(u)
  /// [N·m], without a pass over K: with f_c = R − K u + F, |f_c| ≤ |R| + |K||u| + |F|, so the
  /// floor is at most eps (2 ‖|K||u|‖_h + 2 ‖F‖_h + ‖R‖_h) (HermiteBeam::stiffness_magnitude_bound).
  static double residual_floor_bound(const HermiteBeam& beam, const Eigen::VectorXd& u, double residual_norm);
  /// The largest |v_i| over the deflection unknowns of v (nodal w; slopes left out) [m].
  static double max_abs_deflection(const HermiteBeam& beam, const Eigen::VectorXd& v);
  /// The deflection scale of the accuracy promised at the floor, max(max_k |w_k|, L |tan θ_G|) [m].
  static double deflection_scale(const HermiteBeam& beam, const Eigen::VectorXd& u);

private:
  BeamSolverOptions options_;
  SparseLdlt ldlt_;
  Eigen::SparseMatrix<double> J_, J_trial_;
  EnergyRay ray_;
  /// The sparsity pattern the symbolic analysis is of (outer and inner indices of K).
  std::vector<int> analysed_outer_, analysed_inner_;
};

}  // namespace vfbeam
