#include "vfbeam/io/coupled_json.hpp"

namespace vfbeam {

using nlohmann::json;

void to_json(json& j, const VocalProcessLoad& load) {
  j = {{"force_x", load.fx_N}, {"force_y", load.fy_N}, {"moment", load.moment_N_m}};
}

void to_json(json& j, const TwoWayReport& t) {
  j = t.load;
  j.update({{"newton_iterations", t.newton_iterations},
            {"method", to_string(t.method)},
            {"condensed_beam_solves", t.condensed_beam_solves},
            {"homotopy", t.homotopy()},
            {"homotopy_points", t.homotopy_points},
            {"residual_norm", t.residual_norm}});
}

}  // namespace vfbeam
