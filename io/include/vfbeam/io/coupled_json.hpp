#pragma once
/// \file coupled_json.hpp
/// The JSON of a coupled solution's two-way report (nlohmann to_json, found by
/// argument-dependent lookup): the "two_way" object of `vfbeam shape --coupling two-way`
/// without the solution's status and message (shape_summary_json adds them).
#include <nlohmann/json.hpp>

#include "vfbeam/solvers/coupled/coupled_model.hpp"

namespace vfbeam {

/// {"force_x", "force_y" [N], "moment" [N·m]}.
void to_json(nlohmann::json& j, const VocalProcessLoad& load);
/// The load's keys and {"newton_iterations", "method", "condensed_beam_solves", "homotopy",
/// "homotopy_points", "residual_norm" [-]}; the one-way solution it holds is the summary's
/// "one_way".
void to_json(nlohmann::json& j, const TwoWayReport& t);

}  // namespace vfbeam
