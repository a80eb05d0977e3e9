#include "vfbeam/solvers/coupled_model.hpp"

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam {

void CoupledSettings::validate() const {
  posture_parameters(set, posture_overrides);
  beam.validate();
  require_in_closed("elements", elements, 1, kMaxBeamElements);
  pattern.validate();
  beam_solver.validate();
  posture_solver.validate();
}

std::vector<std::string> CoupledSolution::warnings() const {
  std::vector<std::string> all = posture.warnings;
  all.insert(all.end(), shape.warnings.begin(), shape.warnings.end());
  return all;
}

CoupledModel::CoupledModel(CoupledSettings settings)
    : settings_((settings.validate(), std::move(settings))),
      posture_(posture_parameters(settings_.set, settings_.posture_overrides), settings_.posture),
      beam_(settings_.elements, settings_.anterior),
      beam_solver_(settings_.beam_solver) {}

CoupledSolution CoupledModel::solve(const Activations& a, const Eigen::VectorXd* beam_guess) {
  a.validate();
  CoupledSolution s;
  s.posture = solve_posture_equilibrium(posture_, a, settings_.posture_solver);
  if (!succeeded(s.posture.status)) {
    s.status = s.posture.status;
    s.message = "posture: " + s.posture.message;
    return s;
  }
  s.load = beam_load_from_posture(s.posture.outputs, a.ta);
  s.load.validate();
  s.section = compute_section(settings_.beam, s.load);
  beam_.set_problem_with_section(settings_.beam, s.section, s.load);
  s.beam = beam_solver_.solve(beam_, beam_guess ? *beam_guess : Eigen::VectorXd());
  s.shape = postprocess(beam_, s.section, s.beam.u, settings_.pattern);
  s.status = s.beam.status;
  s.message = "beam: " + s.beam.message;
  return s;
}

CoupledSolution solve_shape(const CoupledSettings& settings, const Activations& a) {
  CoupledModel model(settings);
  return model.solve(a);
}

}  // namespace vfbeam
