#include "vfbeam/solvers/shape_summary.hpp"

#include "vfbeam/core/warnings.hpp"
#include "vfbeam/solvers/beam_run.hpp"
#include "vfbeam/solvers/posture_run.hpp"

namespace vfbeam {

BeamRunInput beam_run_input(const CoupledSettings& settings, const BeamLoad& load) {
  BeamRunInput in;
  in.params = settings.beam;
  in.load = load;
  in.elements = settings.elements;
  in.anterior = settings.anterior;
  in.pattern = settings.pattern;
  in.solver = settings.beam_solver;
  return in;
}

PostureRunInput posture_run_input(const CoupledSettings& settings, const Activations& a) {
  PostureRunInput in;
  in.activations = a;
  in.set = settings.set;
  in.overrides = settings.posture_overrides;
  in.model = settings.posture;
  in.static_options = settings.posture_solver;
  return in;
}

nlohmann::json shape_summary_json(const CoupledSettings& settings, const Activations& a, const CoupledSolution& s,
                                  const std::vector<std::string>& extra_warnings) {
  const PostureRunInput pin = posture_run_input(settings, a);
  const PostureRunOutput pout = posture_run_output(s.posture);
  const BeamRunInput bin = beam_run_input(settings, s.load);
  BeamRunOutput bout;
  bout.section = s.section;
  bout.result = s.beam;
  bout.solution = s.shape;
  nlohmann::json j;
  j["posture"] = posture_summary_json(pin, pout);
  j["beam"] = succeeded(s.posture.status) ? beam_summary_json(bin, bout) : nlohmann::json(nullptr);
  j["status"] = to_string(s.status);
  j["warnings"] = joined(s.warnings(), extra_warnings);
  return j;
}

}  // namespace vfbeam
