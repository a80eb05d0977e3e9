#pragma once
/// \file coupled_model.hpp
/// The coupled model of the paper's Section 4 (one way, assumption 7): activations → posture
/// static equilibrium → (ε̄, θ_G) → beam, with the TA activation shared.
#include <memory>
#include <string>
#include <vector>

#include "vfbeam/core/beam_parameters.hpp"
#include "vfbeam/core/glottal_pattern.hpp"
#include "vfbeam/core/posture_model.hpp"
#include "vfbeam/core/section.hpp"
#include "vfbeam/solvers/beam_solution.hpp"
#include "vfbeam/solvers/beam_solver.hpp"
#include "vfbeam/solvers/posture_static_solver.hpp"

namespace vfbeam {

struct CoupledSettings {
  std::string set = "Alzamendi2020";   ///< posture parameter set
  PostureOverrides posture_overrides;  ///< values replacing the set's (posture_parameters())
  PostureModelOptions posture;
  BeamParameters beam;                 ///< θ0 of the beam lives here (default 0.2540 rad)
  int elements = 100;
  AnteriorCondition anterior = AnteriorCondition::full;
  PatternOptions pattern;
  BeamSolverOptions beam_solver;
  PostureStaticOptions posture_solver;
  void validate() const;               ///< throws InvalidInput
};

/// The beam's load from a posture: ε̄ = ε_VF, θ_G = atan(ξ02/(Lg0(1+ε_VF))), a_ta shared.
inline BeamLoad beam_load_from_posture(const PostureOutputs& o, double a_ta) {
  return {o.strain, o.theta_g, a_ta};
}

struct CoupledSolution {
  SolverStatus status = SolverStatus::max_iterations;
  std::string message;
  PostureStaticResult posture;
  BeamLoad load;
  SectionProperties section;
  BeamSolverResult beam;
  BeamSolution shape;
  /// The posture's and the shape's warnings, in that order.
  std::vector<std::string> warnings() const;
};

class CoupledModel {
public:
  explicit CoupledModel(CoupledSettings settings);
  const CoupledSettings& settings() const { return settings_; }
  const PostureModel& posture_model() const { return posture_; }

  /// Point solve. `beam_guess` (free beam unknowns) warm-starts the beam Newton.
  CoupledSolution solve(const Activations& a, const Eigen::VectorXd* beam_guess = nullptr);

private:
  CoupledSettings settings_;
  PostureModel posture_;
  HermiteBeam beam_;
  BeamSolver beam_solver_;
};

/// One coupled point solve, in one call: CoupledModel(settings).solve(a). For many solves
/// with the same settings keep a CoupledModel (its set-up is reused) or use solve_batch.
CoupledSolution solve_shape(const CoupledSettings& settings, const Activations& a);

}  // namespace vfbeam
