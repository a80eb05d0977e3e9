#include "vfbeam/io/posture_json.hpp"

namespace vfbeam {

using nlohmann::json;

void to_json(json& j, const Activations& a) { j = muscle_object(std::array<double, 5>{a.lca, a.ia, a.pca, a.ct, a.ta}); }

void to_json(json& j, const PostureOutputs& o) {
  j = json::object();
  const auto v = posture_output_values(o);
  for (std::size_t k = 0; k < v.size(); ++k) j[posture_output_keys()[k]] = v[k];
}

void to_json(json& j, const PostureModelOptions& m) {
  j = {{"collision", m.collision ? "on" : "off"},
       {"collision_search", m.search == CollisionSearch::original ? "original" : "closed-form"}};
}

void to_json(json& j, const PostureStaticResult& r) {
  j = r.outputs;
  j.update({{"status", to_string(r.status)},
            {"message", r.message},
            {"strain_ct", r.outputs.strain_ct},
            {"iterations", r.iterations},
            {"residual_norm", r.residual_norm_N},
            {"warnings", r.warnings}});
}

void to_json(json& j, const PostureOptions& in) {
  j = in.model;
  j.update({{"set", in.set},
            {"overrides", in.overrides},
            {"method", to_string(in.method)},
            {"activations", in.activations}});
}

}  // namespace vfbeam
