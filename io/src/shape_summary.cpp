#include "vfbeam/io/shape_summary.hpp"

#include <initializer_list>

#include "vfbeam/core/warnings.hpp"
#include "vfbeam/io/beam_json.hpp"
#include "vfbeam/io/beam_summary.hpp"
#include "vfbeam/io/coupled_json.hpp"
#include "vfbeam/io/posture_json.hpp"
#include "vfbeam/io/posture_summary.hpp"

namespace vfbeam {
namespace {

/// The members `keys` of the JSON object of v.
nlohmann::json picked(const nlohmann::json& v, std::initializer_list<const char*> keys) {
  nlohmann::json j = nlohmann::json::object();
  for (const char* k : keys) j[k] = v.at(k);
  return j;
}

}  // namespace

BeamOptions beam_options(const CoupledSettings& settings, const BeamLoad& load) {
  BeamOptions in;
  in.params = settings.beam;
  in.load = load;
  in.elements = settings.elements;
  in.anterior = settings.anterior;
  in.pattern = settings.pattern;
  in.solver = settings.beam_solver;
  return in;
}

PostureOptions posture_options(const CoupledSettings& settings, const Activations& a) {
  PostureOptions in;
  in.activations = a;
  in.set = settings.set;
  in.overrides = settings.posture_overrides;
  in.model = settings.posture;
  in.static_options = settings.posture_solver;
  return in;
}

nlohmann::json shape_summary_json(const CoupledSettings& settings, const Activations& a, const CoupledSolution& s,
                                  const std::vector<std::string>& extra_warnings) {
  const PostureOptions pin = posture_options(settings, a);
  const PostureResult pout = posture_result(s.posture);
  const BeamOptions bin = beam_options(settings, s.load);
  BeamResult bout;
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
    j["two_way"] = t;
    j["two_way"]["status"] = to_string(s.status);
    j["two_way"]["message"] = s.message;
    // The paper's one-way solution at the same activations, to compare with: a few of its
    // beam summary's and posture outputs' keys.
    j["one_way"] = picked(t.one_way_shape, {"pattern", "posterior_gap", "max_gap", "gap_area", "contact_length",
                                            "posterior_reaction"});
    j["one_way"].update(picked(t.one_way_posture, {"strain", "theta_g", "xi02"}));
  }
  j["warnings"] = joined(s.warnings(), extra_warnings);
  return j;
}

}  // namespace vfbeam
