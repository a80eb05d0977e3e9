#include "vfbeam/solvers/shape_summary.hpp"

#include "vfbeam/core/warnings.hpp"
#include "vfbeam/solvers/beam_run.hpp"
#include "vfbeam/solvers/posture_run.hpp"

namespace vfbeam {

nlohmann::json shape_summary_json(const CoupledSettings& settings, const Activations& a, const CoupledSolution& s,
                                  const std::vector<std::string>& extra_warnings) {
  PostureRunInput pin;
  pin.activations = a;
  pin.set = settings.set;
  pin.overrides = settings.posture_overrides;
  pin.model = settings.posture;
  const PostureRunOutput pout = posture_run_output(s.posture);
  BeamRunInput bin;
  bin.params = settings.beam;
  bin.load = s.load;
  bin.elements = settings.elements;
  bin.anterior = settings.anterior;
  bin.pattern = settings.pattern;
  bin.solver = settings.beam_solver;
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
