#pragma once
/// \file coupled_model.hpp
/// The coupled model of the paper's Section 4 (one way, assumption 7): activations → posture
/// static equilibrium → (ε̄, θ_G) → beam, with the TA activation shared.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vfbeam/core/beam_parameters.hpp"
#include "vfbeam/core/glottal_pattern.hpp"
#include "vfbeam/core/posture_model.hpp"
#include "vfbeam/core/section.hpp"
#include "vfbeam/solvers/beam/beam_solution.hpp"
#include "vfbeam/solvers/beam/beam_solver.hpp"
#include "vfbeam/solvers/posture/posture_static_solver.hpp"

namespace vfbeam {

/// How posture and beam are coupled (docs/coupling.md §1, §5).
enum class Coupling {
  one_way,  ///< the paper (assumption 7): posture → (ε̄, θ_G) → beam
  two_way,  ///< the beam's posterior reaction also acts on the arytenoid; solved jointly
};
/// "one-way" or "two-way".
const char* to_string(Coupling c);

struct CoupledSettings {
  std::string set = "Alzamendi2020";   ///< posture parameter set
  PostureOverrides posture_overrides;  ///< values replacing the set's (posture_parameters())
  PostureModelOptions posture;
  BeamParameters beam;                 ///< θ0 of the beam lives here (default 0.2540 rad)
  int elements = 100;
  AnteriorCondition anterior = AnteriorCondition::full;
  PatternOptions pattern;
  BeamSolverOptions beam_solver;
  Coupling coupling = Coupling::one_way;
  /// Under two-way coupling, where plain Newton from the one-way solution fails: try Newton on
  /// the posture balance with the beam condensed (TwoWayReport::method) before the damped
  /// Newton and the homotopy in the coupling strength. false leaves those two, e.g. to
  /// cross-check the homotopy's solution.
  bool two_way_condensed_newton = true;
  PostureStaticOptions posture_solver;
  void validate() const;               ///< throws InvalidInput
};

/// The beam's load from a posture: ε̄ = ε_VF, θ_G = atan(ξ02/(Lg0(1+ε_VF))), a_ta shared.
inline BeamLoad beam_load_from_posture(const PostureOutputs& o, double a_ta) {
  return {o.strain, o.theta_g, a_ta};
}

/// A change of θ_G between the one-way and the two-way solution beyond which the two-way
/// result carries a warning [rad] (0.1 rad is 11° of glottic angle).
inline constexpr double kLargeTwoWayChange_rad = 0.1;

/// How the joint system of two-way coupling was solved from the one-way solution.
enum class TwoWayMethod {
  newton,            ///< plain, then damped, Newton on the joint system
  condensed_newton,  ///< Newton on the posture balance with the beam in equilibrium after every step
  homotopy,          ///< the continuation in the coupling strength s, polished by Newton
};
/// "newton", "condensed_newton" or "homotopy".
const char* to_string(TwoWayMethod m);

/// How a two-way solution was reached, and the one-way solution it started from.
struct TwoWayReport {
  /// Joint Newton iterations at full coupling (condensed Newton: its outer steps and final
  /// joint iterations; after the homotopy: the polishing ones).
  int newton_iterations = 0;
  TwoWayMethod method = TwoWayMethod::newton;
  int condensed_beam_solves = 0;   ///< beam solves of the condensed Newton, also when it failed and another route followed
  bool homotopy() const { return method == TwoWayMethod::homotopy; }
  int homotopy_points = 0;         ///< branch points of the homotopy (0 without one)
  double residual_norm = 0;        ///< CoupledProblem::residual_norm at the solution [-]
  VocalProcessLoad load;           ///< the fold's load on the vocal process at the solution [N, N·m]
  PostureOutputs one_way_posture;  ///< the one-way (paper's) solution at the same activations
  BeamSolution one_way_shape;
};

struct CoupledSolution {
  SolverStatus status = SolverStatus::max_iterations;
  std::string message;
  PostureStaticResult posture;
  BeamLoad load;
  SectionProperties section;
  BeamSolverResult beam;
  BeamSolution shape;
  Coupling coupling = Coupling::one_way;
  std::optional<TwoWayReport> two_way;  ///< set under two-way coupling once the one-way solve succeeded
  /// The posture's and the shape's warnings, in that order.
  std::vector<std::string> warnings() const;
};

class CoupledProblem;

/// The discretisation error's estimate (discretisation_error.hpp) [m] of the beam solution u
/// under `load` with the mesh, anterior condition, beam and solver of `settings`; NaN when it
/// cannot be estimated.
double discretisation_error_m(const CoupledSettings& settings, const BeamLoad& load, const Eigen::VectorXd& u);

/// The point solve at `a` with its discretisation error estimated, on the mesh of
/// settings.elements or, with accuracy_m > 0 (in [1e-9, 1e-4] m), on the first mesh from
/// settings.elements up whose estimate is at most accuracy_m (discretisation_error.hpp's
/// elements_for_accuracy; a warning when kMaxBeamElements does not reach it). `elements`
/// receives the mesh solved. Throws InvalidInput ("accuracy_m").
CoupledSolution solve_with_accuracy(CoupledSettings settings, const Activations& a, double accuracy_m, int& elements);

class CoupledModel;

/// Point solves as solve_with_accuracy, many in turn: the model of every mesh used is kept for
/// the solves that follow (the beam's set-up and symbolic analysis are per mesh), so a study
/// pays the refinement only where a case needs it. Not shared between threads.
class AccurateSolver {
public:
  /// accuracy_m: 0 (the mesh of settings.elements) or in [1e-9, 1e-4] m; throws
  /// InvalidInput("accuracy_m").
  AccurateSolver(CoupledSettings settings, double accuracy_m);
  ~AccurateSolver();
  AccurateSolver(AccurateSolver&&) noexcept;
  /// The solution with its discretisation error estimated; `elements` receives the mesh solved.
  CoupledSolution solve(const Activations& a, int& elements);

private:
  CoupledSettings settings_;
  double accuracy_m_;
  std::map<int, std::unique_ptr<CoupledModel>> models_;
};

class CoupledModel {
public:
  explicit CoupledModel(CoupledSettings settings);
  ~CoupledModel();
  CoupledModel(CoupledModel&&) noexcept;
  const CoupledSettings& settings() const { return settings_; }
  const PostureModel& posture_model() const { return posture_; }

  /// Point solve. `beam_guess` (free beam unknowns) warm-starts the beam Newton. Under two-way
  /// coupling the one-way solution comes first; from it, in turn: plain Newton on the joint
  /// system (posture and beam with the fold's load, exact Jacobian); the condensed Newton (the
  /// posture balance with the beam brought back to equilibrium after every step, see
  /// CoupledSettings::two_way_condensed_newton); damped Newton on the joint system; the homotopy
  /// in the coupling strength s from 0 to 1 by pseudo-arclength continuation, polished by Newton.
  /// `posture_guess` (joint state) starts the posture Newton there instead of at rest (the
  /// safeguarded path from rest follows when it fails).
  CoupledSolution solve(const Activations& a, const Eigen::VectorXd* beam_guess = nullptr,
                        const JointState<double>* posture_guess = nullptr);

  /// Sets s.shape.discretisation_error_m for a solution that succeeded: one solve of the beam on
  /// half the mesh at the same load (discretisation_error.hpp). For the results a front end
  /// reports, never inside iterations.
  void estimate_discretisation_error(CoupledSolution& s) const;

private:
  CoupledSettings settings_;
  PostureModel posture_;
  HermiteBeam beam_;
  BeamSolver beam_solver_;
  std::unique_ptr<CoupledProblem> problem_;  // the joint system, for two-way coupling
  CoupledSolution solve_two_way(const Activations& a, CoupledSolution one_way);
  /// The beam's load and section from a posture, beam_ set up for them, and the beam solved
  /// from `guess` (empty: from zero). Throws InvalidInput where the posture is outside the
  /// model's range (BeamLoad::validate, compute_section).
  BeamSolverResult solve_beam(const PostureOutputs& o, double a_ta, const Eigen::VectorXd& guess, BeamLoad& load,
                              SectionProperties& section);
};

/// One coupled point solve (`vfbeam shape`), in one call: CoupledModel(settings).solve(a). For
/// many solves with the same settings keep a CoupledModel (its set-up is reused) or use
/// run_batch. Its result keeps the name CoupledSolution: it is the coupled model's solution,
/// which CoupledModel::solve, AccurateSolver::solve and FitSolution::solution hold too.
CoupledSolution run_shape(const CoupledSettings& settings, const Activations& a);

/// Deprecated: the name before the entry points' one convention (docs/layout.md, "Entry points").
[[deprecated("use run_shape")]] inline CoupledSolution solve_shape(const CoupledSettings& settings,
                                                                   const Activations& a) {
  return run_shape(settings, a);
}

}  // namespace vfbeam
