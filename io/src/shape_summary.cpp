#include "vfbeam/io/shape_summary.hpp"

#include "vfbeam/core/warnings.hpp"
#include "vfbeam/io/beam_summary.hpp"
#include "vfbeam/io/posture_summary.hpp"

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
  j["coupling"] = to_string(settings.coupling);
  if (s.two_way) {
    const TwoWayReport& t = *s.two_way;
    const BeamSolution& o = t.one_way_shape;
    j["two_way"] = {{"status", to_string(s.status)},
                    {"message", s.message},
                    {"newton_iterations", t.newton_iterations},
                    {"method", to_string(t.method)},
                    {"condensed_beam_solves", t.condensed_beam_solves},
                    {"homotopy", t.homotopy()},
                    {"homotopy_points", t.homotopy_points},
                    {"residual_norm", t.residual_norm},
                    {"force_x", t.load.fx_N},
                    {"force_y", t.load.fy_N},
                    {"moment", t.load.moment_N_m}};
    // The paper's one-way solution at the same activations, to compare with.
    j["one_way"] = {{"pattern", to_string(o.pattern)},
                    {"posterior_gap", o.posterior_gap_m},
                    {"max_gap", o.max_gap_m},
                    {"gap_area", o.gap_area_m2},
                    {"contact_length", o.contact.contact_length_m},
                    {"posterior_reaction", o.posterior_reaction_N},
                    {"strain", t.one_way_posture.strain},
                    {"theta_g", t.one_way_posture.theta_g},
                    {"xi02", t.one_way_posture.xi02}};
  }
  j["warnings"] = joined(s.warnings(), extra_warnings);
  return j;
}

}  // namespace vfbeam
